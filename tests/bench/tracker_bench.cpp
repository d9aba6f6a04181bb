// How well a drone holds a formation offset on a GPS-tracked target (run: docs/benchmarks.md).
// A rider on the bends scene's road (tests/missions/bends.yaml: sets off at 1.5 m/s^2 to 4 m/s, two
// 45-degree bends of 8 m radius), GPS fixes at 10 Hz with sigma 1 m delivered 0.1 s late. The drone is
// a first-order vehicle (0.3 s, 4 m/s^2) under the executor's tracking controller, fed through the
// executor's chain (estimate, RT smoother, trailer, offset); its error is taken against the same offset
// on the true target towing the same trailer, as the report measures it. Side by side, over 15 seeds,
// from the system as it was to as it is one change at a time: fixes with the receiver's Doppler velocity
// (sigma 0.1 m/s), the bar turned by the RT's velocity instead of towed by its position, and the bar as
// long as the shot's offset instead of half of it. Run: build/bin/tracker_bench (5 s).
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <random>

#include "cf/common/shots/target_motion.hpp"
#include "cf/common/shots/trailer_reference.hpp"
#include "cf/shot_executor/behaviours.hpp"
#include "cf/shot_executor/controllers.hpp"
#include "cf/shot_executor/rt_smoother.hpp"
#include "cf/target_tracker/target_filter.hpp"

namespace cf {
namespace {

// The bar as it was towed before: by the RT's position, the trailer moved along the bar by the
// velocity's component along it. Kept here only to measure against.
class PositionTowedBar {
 public:
  PositionTowedBar(double length, const Vec3& p, double heading)
      : length_(length), q_(p.head<2>() - length * Vec2(std::cos(heading), std::sin(heading))), heading_(heading) {}
  double update(const Vec3& position, const Vec3& velocity) {
    const Vec2 p = position.head<2>();
    Vec2 b = p - q_;
    b = b.norm() > 1e-9 ? Vec2(b.normalized()) : Vec2(std::cos(heading_), std::sin(heading_));
    q_ += velocity.head<2>().dot(b) * b * kDt;
    const Vec2 bar = p - q_;
    if (bar.norm() > 1e-9) heading_ = std::atan2(bar.y(), bar.x());
    return heading_;
  }
  static constexpr double kDt = 0.02;

 private:
  double length_;
  Vec2 q_;
  double heading_;
};

struct Variant {
  const char* name;
  bool doppler;         // fixes carry the receiver's velocity (sigma kVelocitySigma)
  bool position_towed;  // the bar as it was towed
  double bar_per_offset;
};

struct Offset {
  const char* name;
  Vec3 offset;  // in the RT frame
};

struct Result {
  double estimate_rms = 0, course_rms_deg = 0, drone_rms = 0;
};

Result fly(const Variant& variant, const Offset& shot, unsigned seed) {
  constexpr double kDt = PositionTowedBar::kDt, kSigma = 1.0, kDelay = 0.1, kEnd = 78.0, kSettle = 8.0,
                   kVelocitySigma = 0.1;
  const double bar = std::max(5.0, variant.bar_per_offset * shot.offset.head<2>().norm());
  TargetSpec spec;
  spec.route = {{0, 0, 0}, {120, 0, 0}, {180, 60, 0}, {300, 60, 0}};
  spec.speed = 4.0;
  spec.acceleration = 1.5;
  const TargetMotion rider(spec);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 1.0);
  tracker::TargetFilter filter(tracker::FilterSettings{});
  executor::RtSmoother smoother(executor::ExecutorSettings{}.rt_smoothing_bandwidth);
  executor::DroneTrackingController control(executor::TrackingGains{.max_speed = 10.0});
  TrailerReference ideal_bar(bar), flown_bar(bar);
  ideal_bar.reset({Vec3::Zero(), Vec3::Zero(), 0.0});
  flown_bar.reset({Vec3::Zero(), Vec3::Zero(), 0.0});
  PositionTowedBar old_bar(bar, Vec3::Zero(), 0.0);
  std::vector<tracker::Fix> in_flight;  // fixes taken, not yet delivered
  Vec3 p = shot.offset, v = Vec3::Zero();
  double est_sq = 0, course_sq = 0, drone_sq = 0;
  int n = 0, courses = 0;
  std::uint64_t seq = 0;
  bool started = false;
  double last_heading = 0.0;
  for (int step = 0; step * kDt < kEnd; ++step) {
    const double t = step * kDt;
    if (step % 5 == 0) {
      tracker::Fix fix;
      fix.seq = ++seq;
      fix.stamp = t;
      fix.position = rider.position(t) + kSigma * Vec3(noise(rng), noise(rng), 0);
      fix.sigma = kSigma;
      if (variant.doppler) {
        fix.velocity = rider.velocity(t) + kVelocitySigma * Vec3(noise(rng), noise(rng), 0);
        fix.velocity_sigma = kVelocitySigma;
      }
      in_flight.push_back(fix);
    }
    while (!in_flight.empty() && in_flight.front().stamp + kDelay <= t + 1e-9) {
      filter.add(in_flight.front());
      in_flight.erase(in_flight.begin());
    }
    const auto e = filter.estimate_at(t);
    if (!e) continue;
    if (!started) smoother.reset(e->position, e->velocity), started = true;
    smoother.update(e->position, e->velocity, kDt);
    const double heading = variant.position_towed
                               ? old_bar.update(smoother.position(), smoother.velocity())
                               : flown_bar.update(smoother.position(), smoother.velocity(), kDt).heading;
    const double true_heading = ideal_bar.update(rider.position(t), rider.velocity(t), kDt).heading;
    ShotReference ref;
    ref.position = smoother.position() + yaw_rotation(heading) * shot.offset;
    // The offset's own motion as the bar turns, fed forward as the executor's geometry does.
    const double turn = (heading - last_heading) / kDt;
    last_heading = heading;
    ref.velocity = smoother.velocity() + turn * Vec3::UnitZ().cross(yaw_rotation(heading) * shot.offset);
    const executor::VelocityCommand cmd = control.update(p, 0.0, ref, 0.0, kDt);
    Vec3 a = (cmd.velocity - v) / 0.3;
    if (a.norm() > 4.0) a *= 4.0 / a.norm();
    v += a * kDt;
    p += v * kDt;
    const Vec3 ideal = rider.position(t) + yaw_rotation(true_heading) * shot.offset;
    if (t < kSettle) continue;
    drone_sq += (p - ideal).head<2>().squaredNorm();
    est_sq += (e->position - rider.position(t)).head<2>().squaredNorm();
    ++n;
    const Vec3 tv = rider.velocity(t);
    if (tv.head<2>().norm() > 1.0) {
      course_sq +=
          std::pow(rad2deg(wrap_angle(std::atan2(e->velocity.y(), e->velocity.x()) - std::atan2(tv.y(), tv.x()))), 2);
      ++courses;
    }
  }
  return {std::sqrt(est_sq / n), std::sqrt(course_sq / courses), std::sqrt(drone_sq / n)};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace
}  // namespace cf

int main() {
  using namespace cf;
  // Each step adds one change to the one before: the first is the system as it was, the last as it is.
  const Variant variants[] = {{"fixes, bar by position, half the offset", false, true, 0.5},
                              {"+ Doppler velocity in the fixes", true, true, 0.5},
                              {"+ bar turned by the velocity", true, false, 0.5},
                              {"+ bar as long as the offset (now)", true, false, 1.0}};
  const Offset shots[] = {{"lead +15 m", {15, 0, 0}}, {"chase -15 m", {-15, 0, 0}}, {"side 15 m", {0, 15, 0}}};
  constexpr unsigned kSeeds = 15;
  std::cout << "Median over " << kSeeds << " seeds of RMS errors after 8 s (race 0-78 s, two 45-deg bends):\n"
            << std::fixed << std::setprecision(2);
  for (const auto& shot : shots) {
    std::cout << "\n" << shot.name << ":\n";
    double before = 0;
    for (const auto& variant : variants) {
      std::vector<double> est, course, drone;
      for (unsigned seed = 1; seed <= kSeeds; ++seed) {
        const Result r = fly(variant, shot, seed);
        est.push_back(r.estimate_rms), course.push_back(r.course_rms_deg), drone.push_back(r.drone_rms);
      }
      const double d = median(drone);
      if (before == 0) before = d;
      std::cout << "  " << std::left << std::setw(42) << variant.name << std::right << " estimate " << median(est)
                << " m, course " << median(course) << " deg, drone " << d << " m (before / this " << before / d
                << "x)\n";
    }
  }
  return 0;
}
