#include "cf/common/geometry.hpp"

#include <algorithm>

namespace cf {

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

bool all_finite(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

Mat3 yaw_rotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
}

Mat3 level_look_rotation(const Vec3& direction, double fallback_yaw) {
  const Vec3 x = direction.normalized();
  const Vec3 level = Vec3::UnitZ().cross(x);  // its norm is the horizontal part of x
  const double h = level.norm();
  Vec3 y;
  if (h >= std::sin(kNadirCone)) {
    y = level / h;
  } else {
    const Vec3 fallback = yaw_rotation(fallback_yaw) * Vec3::UnitY();
    const Vec3 start = (fallback - fallback.dot(x) * x).normalized();
    // Turn about the line of sight from the fallback's y to the level y by the fraction h / sin(cone):
    // continuous in the direction, and equal to the level y at the cone's edge.
    double angle = 0.0;
    if (h > 1e-12) {
      const Vec3 end = level / h;
      angle = std::atan2(start.cross(end).dot(x), start.dot(end)) * (h / std::sin(kNadirCone));
    }
    y = Eigen::AngleAxisd(angle, x) * start;
  }
  const Vec3 z = x.cross(y);
  Mat3 r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

PanTilt pan_tilt_of(const Mat3& camera) {
  const Vec3 x = camera.col(0);
  const Vec3 heading = x + camera.col(2);
  PanTilt pt;
  pt.pan = std::atan2(heading.y(), heading.x());
  const double forward = x.x() * std::cos(pt.pan) + x.y() * std::sin(pt.pan);
  pt.tilt = std::atan2(-x.z(), forward);
  return pt;
}

Mat3 pan_tilt_rotation(const PanTilt& pt) {
  return (Eigen::AngleAxisd(pt.pan, Vec3::UnitZ()) * Eigen::AngleAxisd(pt.tilt, Vec3::UnitY())).toRotationMatrix();
}

Vec3 direction_from_pan_tilt(double heading, double tilt) {
  return {std::cos(tilt) * std::cos(heading), std::cos(tilt) * std::sin(heading), -std::sin(tilt)};
}

Vec3 skew_vee(const Mat3& r) {
  const Mat3 s = 0.5 * (r - r.transpose());
  return {s(2, 1), s(0, 2), s(1, 0)};
}

double angle_between(const Vec3& a, const Vec3& b) {
  const double na = a.norm();
  const double nb = b.norm();
  if (na < 1e-12 || nb < 1e-12) return 0.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

bool inside_polygon(const std::vector<Vec3>& polygon, const Vec2& p) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec3& a = polygon[i];
    const Vec3& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

ClosestApproach closest_approach(const Vec3& relative_position, const Vec3& relative_velocity, double horizon) {
  const double speed_sq = relative_velocity.squaredNorm();
  const double t =
      speed_sq > 1e-12 ? std::clamp(-relative_position.dot(relative_velocity) / speed_sq, 0.0, horizon) : 0.0;
  return {t, (relative_position + t * relative_velocity).norm()};
}

}  // namespace cf
