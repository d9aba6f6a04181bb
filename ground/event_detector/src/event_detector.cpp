#include "cf/event_detector/event_detector.hpp"

#include <algorithm>

namespace cf::event_detector {
namespace {

// Horizontal distance: a `reaches` point is a place on the course; the target's height (a boat, a
// runner's GPS on a pole) does not make it reach it or not.
double distance(const Vec3& a, const Vec3& b) {
  return (a - b).head<2>().norm();
}

// Fraction along a -> b where the distance to the point first equals the radius (a outside, b inside).
double entry_fraction(const Vec3& a, const Vec3& b, const Vec3& point, double radius) {
  const Vec2 d = (b - a).head<2>();
  const Vec2 f = (a - point).head<2>();
  const double qa = d.squaredNorm();
  if (qa < 1e-12) return 1.0;
  const double qb = 2.0 * f.dot(d);
  const double qc = f.squaredNorm() - radius * radius;
  const double disc = std::max(0.0, qb * qb - 4.0 * qa * qc);
  return std::clamp((-qb - std::sqrt(disc)) / (2.0 * qa), 0.0, 1.0);
}

}  // namespace

EventDetector::EventDetector(const Mission& mission, const DetectorSettings& settings) : settings_(settings) {
  for (const auto& e : mission.events) {
    if (e.automatic) watched_.push_back({e.id, e.when_target, e.when_point, e.when_radius});
  }
}

void EventDetector::on_raised(const std::string& event_id) {
  if (std::any_of(watched_.begin(), watched_.end(), [&](const Watched& w) { return w.id == event_id; }))
    fired_.insert(event_id);
}

std::vector<DetectedEvent> EventDetector::on_estimate(const TargetFix& fix) {
  std::vector<DetectedEvent> out;
  if (fix.stale) return out;
  const auto key = std::make_pair(fix.target_id, fix.estimator);
  const auto prev_it = last_.find(key);
  std::optional<TargetFix> prev;
  if (prev_it != last_.end()) {
    if (fix.stamp <= prev_it->second.stamp) return out;  // old or repeated: the series only goes forward
    prev = prev_it->second;
  }
  last_[key] = fix;
  for (const auto& w : watched_) {
    if (w.target != fix.target_id || fired_.count(w.id) != 0) continue;
    const double d = distance(fix.position, w.point);
    if (d > w.radius) continue;
    double time = fix.stamp;
    const bool from_outside = prev && distance(prev->position, w.point) > w.radius;
    if (from_outside && fix.stamp - prev->stamp <= settings_.max_interpolation_gap) {
      time = prev->stamp + entry_fraction(prev->position, fix.position, w.point, w.radius) * (fix.stamp - prev->stamp);
    }
    fired_.insert(w.id);
    out.push_back({w.id, time,
                   fix.target_id + " (estimate of " + fix.estimator + ") within " + std::to_string(d).substr(0, 4) +
                       " m of the point (radius " + std::to_string(w.radius).substr(0, 4) + " m)"});
  }
  return out;
}

}  // namespace cf::event_detector
