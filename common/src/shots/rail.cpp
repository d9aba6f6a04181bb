#include "cf/common/shots/rail.hpp"

#include <algorithm>
#include <cmath>

namespace cf {
namespace {

// A corner turning by theta (rad, + left) with peak curvature 1: curvature
// k(s) = theta / S * (1 - cos(2 pi s / S)) over S = 2 |theta|, so its integral is theta and its peak 1.
// Returned in the frame of the incoming direction, from the corner's entry point, one point per step;
// `entry` is how far before the vertex the corner starts (it ends as far after it, by symmetry).
struct CornerShape {
  std::vector<Vec2> points;
  std::vector<double> headings;         // the curve's own heading at each point, from the incoming direction's
  std::vector<double> curvatures;       // and its curvature there (for a peak of 1)
  std::vector<double> curvature_rates;  // d curvature / d s (for a radius of 1)
  double entry = 0.0;
};

CornerShape corner_shape(double theta) {
  constexpr int kSteps = 200;
  const double length = 2.0 * std::abs(theta);
  const double ds = length / kSteps;
  auto heading = [&](double s) { return theta / length * (s - length / (2 * kPi) * std::sin(2 * kPi * s / length)); };
  auto curvature = [&](double s) { return theta / length * (1.0 - std::cos(2 * kPi * s / length)); };
  auto curvature_rate = [&](double s) { return theta / length * 2 * kPi / length * std::sin(2 * kPi * s / length); };
  CornerShape c;
  Vec2 p = Vec2::Zero();
  c.points.push_back(p);
  c.headings.push_back(0.0);
  c.curvatures.push_back(0.0);
  c.curvature_rates.push_back(0.0);
  for (int i = 0; i < kSteps; ++i) {  // Simpson's rule on the unit tangent over each step
    const double s = i * ds;
    auto t = [&](double x) { return Vec2(std::cos(heading(x)), std::sin(heading(x))); };
    p += ds / 6.0 * (t(s) + 4.0 * t(s + ds / 2) + t(s + ds));
    c.points.push_back(p);
    c.headings.push_back(i + 1 == kSteps ? theta : heading(s + ds));
    c.curvatures.push_back(i + 1 == kSteps ? 0.0 : curvature(s + ds));
    c.curvature_rates.push_back(i + 1 == kSteps ? 0.0 : curvature_rate(s + ds));
  }
  // The exit lies on the outgoing line through the vertex at (entry, 0): p = (entry, 0) + entry * (cos, sin).
  c.entry = p.y() / std::sin(theta);
  return c;
}

Vec2 horizontal_unit(const Vec3& d) {
  const Vec2 h = d.head<2>();
  return h.norm() > 1e-9 ? Vec2(h.normalized()) : Vec2::Zero();
}

}  // namespace

Rail Rail::rounded(const std::vector<Vec3>& points, double corner_radius, double heading_if_static) {
  const Rail sharp(points, heading_if_static);
  const auto& v = sharp.points_;
  if (corner_radius <= 0.0 || v.size() < 3) return sharp;
  constexpr double kLargestTurn = deg2rad(170.0);  // a hairpin has no sensible rounding: it stays a point
  constexpr double kSmallestTurn = 1e-3;
  const std::size_t n = v.size();
  std::vector<double> theta(n, 0.0);
  std::vector<double> entry(n, 0.0);  // per vertex: how far along each of its segments the corner reaches
  std::vector<CornerShape> shape(n);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 a = horizontal_unit(v[i] - v[i - 1]);
    const Vec2 b = horizontal_unit(v[i + 1] - v[i]);
    if (a.isZero() || b.isZero()) continue;
    const double t = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    if (std::abs(t) < kSmallestTurn || std::abs(t) > kLargestTurn) continue;
    theta[i] = t;
    shape[i] = corner_shape(t);
    entry[i] = shape[i].entry * corner_radius;
  }
  auto horizontal = [&](std::size_t i) { return (v[i + 1] - v[i]).head<2>().norm(); };
  const std::vector<double> wanted = entry;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (theta[i] == 0.0) continue;
    // Each segment is shared by the corners at its two ends in proportion to what they ask for.
    auto share = [&](std::size_t seg, double mine, double other) {
      return mine + other > horizontal(seg) ? horizontal(seg) * mine / (mine + other) : mine;
    };
    entry[i] = std::min(share(i - 1, wanted[i], wanted[i - 1]), share(i, wanted[i], wanted[i + 1]));
  }
  // Each point with the heading the curve has there (NaN at a corner left sharp: no heading of its own).
  std::vector<Vec3> out;
  std::vector<double> headings;
  std::vector<double> curvatures;
  std::vector<double> curvature_rates;
  auto add = [&](const Vec3& p, double h, double k = 0.0, double dk = 0.0) {
    if (!out.empty() && (p - out.back()).norm() < 1e-9) return;
    out.push_back(p);
    headings.push_back(h);
    curvatures.push_back(k);
    curvature_rates.push_back(dk);
  };
  auto segment_heading = [&](std::size_t i) {
    const Vec2 d = horizontal_unit(v[i + 1] - v[i]);
    return d.isZero() ? std::nan("") : std::atan2(d.y(), d.x());
  };
  add(v.front(), segment_heading(0));
  for (std::size_t i = 1; i + 1 < n; ++i) {
    if (theta[i] == 0.0) {
      add(v[i], std::nan(""));
      continue;
    }
    const double scale = entry[i] / shape[i].entry;  // this corner's own peak-curvature radius
    const Vec3 in_dir = v[i] - v[i - 1];
    const Vec3 out_dir = v[i + 1] - v[i];
    const Vec3 from = v[i] - in_dir * (entry[i] / in_dir.head<2>().norm());
    const Vec3 to = v[i] + out_dir * (entry[i] / out_dir.head<2>().norm());
    const Vec2 a = horizontal_unit(in_dir);
    const double h0 = std::atan2(a.y(), a.x());
    const auto& pts = shape[i].points;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Vec2 local = scale * pts[k];
      const Vec2 xy = from.head<2>() + local.x() * a + local.y() * Vec2(-a.y(), a.x());
      const double u = static_cast<double>(k) / static_cast<double>(pts.size() - 1);
      add(Vec3(xy.x(), xy.y(), from.z() + u * (to.z() - from.z())), wrap_angle(h0 + shape[i].headings[k]),
          shape[i].curvatures[k] / scale, shape[i].curvature_rates[k] / (scale * scale));
    }
  }
  add(v.back(), segment_heading(n - 2));
  Rail r(out, heading_if_static);
  r.headings_ = std::move(headings);
  r.curvatures_ = std::move(curvatures);
  r.curvature_rates_ = std::move(curvature_rates);
  return r;
}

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

std::optional<std::pair<double, double>> Rail::smooth_heading(double s) const {
  if (points_.size() < 2 || headings_.empty()) return std::nullopt;
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segment_at(s);
  if (std::isnan(headings_[i]) || std::isnan(headings_[i + 1])) return std::nullopt;
  // A cubic Hermite of the heading over the segment, from its ends' headings and curvatures: the
  // tangent's rate is continuous from one point to the next, so a speed along the rail gives no steps in
  // the acceleration.
  const double seg = cumulative_[i + 1] - cumulative_[i];
  if (seg <= 0.0) return std::pair{headings_[i], curvatures_[i]};
  const double u = (s - cumulative_[i]) / seg;
  const double u2 = u * u, u3 = u2 * u;
  auto hermite = [&](double p0, double m0, double p1, double m1) {
    return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
  };
  const double h0 = headings_[i];
  const double h1 = h0 + wrap_angle(headings_[i + 1] - h0);
  const double h = hermite(h0, curvatures_[i] * seg, h1, curvatures_[i + 1] * seg);
  // The curvature has its own Hermite (from its rates), so that it too is smooth across points.
  const double k =
      hermite(curvatures_[i], curvature_rates_[i] * seg, curvatures_[i + 1], curvature_rates_[i + 1] * seg);
  return std::pair{h, k};
}

Vec3 Rail::tangent_at(double s) const {
  if (points_.size() < 2) return yaw_rotation(static_heading_) * Vec3::UnitX();
  const std::size_t i = segment_at(std::clamp(s, 0.0, length()));
  const Vec3 d = (points_[i + 1] - points_[i]).normalized();
  const auto smooth = smooth_heading(s);
  if (!smooth) return d;
  // On a rounded corner the heading turns within the segment as the curve does.
  const double level = d.head<2>().norm();
  return {level * std::cos(smooth->first), level * std::sin(smooth->first), d.z()};
}

double Rail::curvature_at(double s) const {
  const auto smooth = smooth_heading(s);
  return smooth ? smooth->second : 0.0;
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
