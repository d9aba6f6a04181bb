#include "cf/common/shots/rail.hpp"

#include <algorithm>

namespace cf {

Rail::Rail(const std::vector<Vec3>& points, double heading_if_static) : static_heading_(heading_if_static) {
  for (const auto& p : points) {
    if (!points_.empty() && (p - points_.back()).norm() < 1e-9) continue;  // repeated waypoint
    points_.push_back(p);
  }
  double acc = 0.0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (i > 0) acc += (points_[i] - points_[i - 1]).norm();
    cumulative_.push_back(acc);
  }
}

std::size_t Rail::segment_at(double s) const {
  if (points_.size() < 2) return 0;
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const auto idx = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - cumulative_.begin() - 1, 0));
  return std::min(idx, points_.size() - 2);
}

Vec3 Rail::point_at(double s) const {
  if (points_.empty()) return Vec3::Zero();
  if (points_.size() == 1) return points_.front();
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segment_at(s);
  const double seg = cumulative_[i + 1] - cumulative_[i];
  const double u = seg > 0 ? (s - cumulative_[i]) / seg : 0.0;
  return points_[i] + u * (points_[i + 1] - points_[i]);
}

Vec3 Rail::tangent_at(double s) const {
  if (points_.size() < 2) return yaw_rotation(static_heading_) * Vec3::UnitX();
  const std::size_t i = segment_at(std::clamp(s, 0.0, length()));
  return (points_[i + 1] - points_[i]).normalized();
}

double Rail::heading_at(double s) const {
  const Vec3 t = tangent_at(s);
  if (t.head<2>().norm() < 1e-6) return static_heading_;  // a vertical segment has no heading
  return std::atan2(t.y(), t.x());
}

std::vector<Vec3> Rail::from(double s) const {
  std::vector<Vec3> out{point_at(s)};
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (cumulative_[i] > s + 1e-9) out.push_back(points_[i]);
  }
  return out;
}

double Rail::project(const Vec3& p) const {
  if (points_.size() < 2) return 0.0;
  double best_s = 0.0;
  double best_d = 1e300;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Vec3 ab = points_[i + 1] - points_[i];
    const double u = std::clamp((p - points_[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double d = (points_[i] + u * ab - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_s = cumulative_[i] + u * ab.norm();
    }
  }
  return best_s;
}

}  // namespace cf
