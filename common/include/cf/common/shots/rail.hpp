#pragma once
// A polyline parametrised by arc length: the RT path of a shot. Every intermediate waypoint is part of
// the rail (the original reduced paths to first-to-last point).
#include <vector>

#include "cf/common/geometry.hpp"

namespace cf {

class Rail {
 public:
  // heading_if_static: X axis (rad, CCW from east) for a rail of one point or zero length.
  explicit Rail(const std::vector<Vec3>& points, double heading_if_static = 0.0);

  [[nodiscard]] double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  [[nodiscard]] bool empty() const { return points_.empty(); }
  [[nodiscard]] const std::vector<Vec3>& points() const { return points_; }
  // Position at arc length s, clamped to [0, length].
  [[nodiscard]] Vec3 point_at(double s) const;
  // Unit tangent (3-D) of the segment containing s; at a vertex, the segment that starts there.
  [[nodiscard]] Vec3 tangent_at(double s) const;
  // Heading (horizontal direction of the tangent), or the static heading for a degenerate rail.
  [[nodiscard]] double heading_at(double s) const;
  // The part of the rail from arc length s on (its first point is point_at(s)).
  [[nodiscard]] std::vector<Vec3> from(double s) const;
  // Arc length of the point of the rail closest to p.
  [[nodiscard]] double project(const Vec3& p) const;

 private:
  [[nodiscard]] std::size_t segment_at(double s) const;
  std::vector<Vec3> points_;
  std::vector<double> cumulative_;  // arc length at each point
  double static_heading_;
};

}  // namespace cf
