#include "cf/common/shots/camera_model.hpp"

#include <algorithm>
#include <cmath>

namespace cf {
namespace {
constexpr double kNear = 0.2;  // m in front of the camera: closer points have no pixel
}  // namespace

CameraIntrinsics intrinsics_for_zoom(double zoom, int width, int height, double wide_hfov) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  const double half = std::atan(std::tan(wide_hfov / 2.0) / std::max(1.0, zoom));
  k.fx = k.fy = (width / 2.0) / std::tan(half);
  k.cx = width / 2.0;
  k.cy = height / 2.0;
  return k;
}

std::optional<Vec2> project(const CameraIntrinsics& k, const Mat3& camera, const Vec3& position, const Vec3& point) {
  const Vec3 c = camera.transpose() * (point - position);
  if (c.x() < kNear) return std::nullopt;
  return Vec2(k.cx - k.fx * c.y() / c.x(), k.cy - k.fy * c.z() / c.x());
}

Vec3 line_of_sight(const CameraIntrinsics& k, const Mat3& camera, const Vec2& pixel) {
  const Vec3 c(1.0, (k.cx - pixel.x()) / k.fx, (k.cy - pixel.y()) / k.fy);
  return (camera * c).normalized();
}

double framing_zoom(Framing f) {
  switch (f) {
    case Framing::ExtremeLong:
      return 1.0;
    case Framing::VeryLong:
      return 1.5;
    case Framing::Long:
      return 2.0;
    case Framing::Medium:
      return 3.0;
    case Framing::MediumCloseUp:
      return 4.0;
    case Framing::CloseUp:
      return 6.0;
    case Framing::OverTheShoulder:
      return 3.0;
  }
  return 1.0;
}

bool in_central_third(const CameraIntrinsics& k, const Vec2& pixel) {
  return std::abs(pixel.x() - k.cx) <= k.width / 6.0 && std::abs(pixel.y() - k.cy) <= k.height / 6.0;
}

}  // namespace cf
