#pragma once
// A polyline parametrised by arc length: the RT path of a shot. Every intermediate waypoint is part of
// the rail (the original reduced paths to first-to-last point). A rail may round its corners: an RT
// that turns on a point drags every offset of a shot round it at once (a drone beside it on the inside
// flies backwards, one ahead of it sweeps sideways at the offset's full length per radian), so a
// rounded rail turns on a curve whose curvature rises and falls smoothly (a raised cosine of arc
// length) and never exceeds 1 / corner_radius: no corner in the heading, none in its rate.
#include <optional>
#include <utility>
#include <vector>

#include "cf/common/geometry.hpp"

namespace cf {

class Rail {
 public:
  // heading_if_static: X axis (rad, CCW from east) for a rail of one point or zero length.
  explicit Rail(const std::vector<Vec3>& points, double heading_if_static = 0.0);
  // The same waypoints with each corner rounded (see above). A corner shares each segment with its
  // neighbours: where the segments are too short for the radius, that corner turns tighter.
  static Rail rounded(const std::vector<Vec3>& points, double corner_radius, double heading_if_static = 0.0);

  [[nodiscard]] double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  [[nodiscard]] bool empty() const { return points_.empty(); }
  [[nodiscard]] const std::vector<Vec3>& points() const { return points_; }
  // Position at arc length s, clamped to [0, length].
  [[nodiscard]] Vec3 point_at(double s) const;
  // Unit tangent (3-D) of the segment containing s; at a vertex, the segment that starts there.
  [[nodiscard]] Vec3 tangent_at(double s) const;
  // d heading / d s (rad/m, + left): a rounded corner's; zero on straight segments and sharp corners.
  [[nodiscard]] double curvature_at(double s) const;
  // Heading (horizontal direction of the tangent), or the static heading for a degenerate rail.
  [[nodiscard]] double heading_at(double s) const;
  // The part of the rail from arc length s on (its first point is point_at(s)).
  [[nodiscard]] std::vector<Vec3> from(double s) const;
  // Arc length of the point of the rail closest to p.
  [[nodiscard]] double project(const Vec3& p) const;

 private:
  [[nodiscard]] std::size_t segment_at(double s) const;
  // A rounded rail's heading and curvature at s, or nothing on a polyline's segment.
  [[nodiscard]] std::optional<std::pair<double, double>> smooth_heading(double s) const;
  std::vector<Vec3> points_;
  std::vector<double> cumulative_;  // arc length at each point
  // A rounded rail's heading, curvature and its rate at each point (NaN: a sharp corner), or none.
  std::vector<double> headings_;
  std::vector<double> curvatures_;
  std::vector<double> curvature_rates_;
  double static_heading_;
};

}  // namespace cf
