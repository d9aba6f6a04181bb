#pragma once
// The camera as a pinhole: intrinsics from the zoom, a world point's pixel and a pixel's line of sight.
// Shared by the simulator (which renders through it), the executor (the zoom a framing asks for) and
// the report (where the shooting target was in the frame, from ground truth).
#include <optional>

#include "cf/common/geometry.hpp"
#include "cf/common/mission/mission.hpp"

namespace cf {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 0.0;  // pixels
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

// Pinhole intrinsics: the widest horizontal field of view at zoom 1, narrowing as 1 / zoom in tangent.
CameraIntrinsics intrinsics_for_zoom(double zoom, int width = 640, int height = 480, double wide_hfov = deg2rad(80.0));

// The pixel (u right, v down) of a world point for a camera at `position` with rotation `camera`
// (x optical axis, y left, z up, to ENU); nothing when the point is behind the camera.
std::optional<Vec2> project(const CameraIntrinsics& k, const Mat3& camera, const Vec3& position, const Vec3& point);

// The unit line of sight (ENU) through pixel (u, v): the inverse of project.
Vec3 line_of_sight(const CameraIntrinsics& k, const Mat3& camera, const Vec2& pixel);

// The zoom a framing type asks for (1 = widest).
double framing_zoom(Framing f);

// Whether a pixel lies in the central third of the image (the middle cell of a 3 x 3 grid).
bool in_central_third(const CameraIntrinsics& k, const Vec2& pixel);

}  // namespace cf
