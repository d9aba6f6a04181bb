#pragma once
// What a drone's camera sees, drawn with OpenCV: sky, a ground plane with a 5 m grid (so motion and
// attitude show), and each target as a saturated coloured disc facing the camera, all projected through the
// true camera pose (position and gimbal attitude) with a pinhole model whose field of view follows the zoom.
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "cf/common/geometry.hpp"

namespace cf::sim {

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

struct TargetAppearance {
  Vec3 position = Vec3::Zero();    // the disc's centre: where the target (its GPS device) is
  double radius = 1.0;             // m
  cv::Scalar colour{0, 110, 255};  // BGR
};

// The targets' colours, by index: distinct, saturated hues that the ground and the sky never have.
cv::Scalar target_colour(std::size_t index);

cv::Mat render_view(const CameraIntrinsics& k, const Mat3& camera, const Vec3& position,
                    const std::vector<TargetAppearance>& targets);

}  // namespace cf::sim
