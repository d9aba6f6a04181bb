// Benchmarks of the shot executor (run: docs/benchmarks.md).
//  - BM_ExecutorStep/<shot>: cost of one control step (drone + gimbal control, trailer, geometry).
//  - smoothing: drone jerk with a noisy target (fixes at 10 Hz, sigma 1.5 m, with a Doppler velocity of
//    sigma 0.1 m/s), following (a) the raw target offset (last fix + offset turned by the heading of the
//    fixes' own motion), (b) the trailer on raw fixes, (c) the trailer on the target tracker's estimates,
//    (d) those through the RT smoother, as the system flies. Printed side by side.
#include <benchmark/benchmark.h>

#include <iostream>
#include <random>

#include "cf/shot_executor/shot_executor.hpp"
#include "cf/target_tracker/target_filter.hpp"

namespace cf::executor {
namespace {

ShotSpec make_shot(ShotType type) {
  ShotSpec s;
  s.type = type;
  s.duration = 1e6;
  s.st_type = StType::Virtual;
  s.rt_path = {{0, 0, 0}, {1e5, 0, 0}};
  s.rt_speed = 3.0;
  auto& p = s.params;
  switch (type) {
    case ShotType::Static:
      p.z_0 = 10;
      break;
    case ShotType::FlyThrough:
      s.st_type = StType::None, p.z_0 = 5, p.tilt_s = 10, p.tilt_e = 20;
      break;
    case ShotType::Elevator:
      s.rt_path = {{0, 0, 0}}, p.z_s = 2, p.z_e = 30;
      break;
    case ShotType::Chase:
      p.x_s = -10, p.x_e = -5, p.z_0 = 3;
      break;
    case ShotType::Lead:
      p.x_s = 10, p.x_e = 5, p.z_0 = 3;
      break;
    case ShotType::Flyby:
      p.x_s = -10, p.x_e = 10, p.y_0 = 8, p.z_0 = 3;
      break;
    case ShotType::Lateral:
      p.y_0 = -10, p.z_0 = 3;
      break;
    case ShotType::Establish:
      p.x_s = 40, p.x_e = 10, p.z_s = 20, p.z_e = 3;
      break;
    case ShotType::Orbit:
      s.rt_path = {{0, 0, 0}}, p.r_0 = 15, p.angular_speed = 5, p.z_0 = 5;
      break;
  }
  return s;
}

void BM_ExecutorStep(benchmark::State& state) {
  const auto type = static_cast<ShotType>(state.range(0));
  ShotExecutor exec(ExecutorSettings{});
  VehicleState v;
  v.flight_state = FlightState::FlyingAuto;
  Mat3 cam = Mat3::Identity();
  const TargetTracks targets;
  const Inputs in{v, cam, targets, false, true};
  PlannedAction a;
  a.kind = ActionKind::Shoot;
  a.shot = make_shot(type);
  ExecutorOutputs out;
  exec.on_order({1, ExecutorOrderKind::StartShot, a, 0.0}, in, 0.0, out);
  double t = 0;
  for (auto _ : state) {
    t += 0.02;
    out = ExecutorOutputs{};
    exec.step(in, t, out);
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(to_string(type));
}
BENCHMARK(BM_ExecutorStep)->DenseRange(0, 8);

// Closed loop: a first-order vehicle (tau 0.3 s, 4 m/s^2) following velocity commands; returns the RMS
// of the jerk of its acceleration after a 5 s settling time.
struct Jerk {
  double rms = 0;
};

Jerk fly_lateral(int variant, unsigned seed) {
  constexpr double dt = 0.02, speed = 3.0, y0 = -20.0, sigma = 1.5, kDoppler = 0.1;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, sigma);
  tracker::TargetFilter filter(tracker::FilterSettings{});
  TrailerReference trailer(std::max(5.0, 0.5 * std::abs(y0)));
  RtSmoother smoother(ExecutorSettings{}.rt_smoothing_bandwidth);
  trailer.reset({Vec3::Zero(), Vec3(speed, 0, 0), 0.0});
  DroneTrackingController ctl(TrackingGains{});
  Vec3 p(0, y0, 3), v(speed, 0, 0), a = Vec3::Zero(), prev_a = Vec3::Zero();
  Vec3 fix = Vec3::Zero(), prev_fix = Vec3::Zero();
  double jerk_sq = 0;
  int count = 0;
  std::uint64_t seq = 0;
  for (double t = 0; t < 120; t += dt) {
    const Vec3 truth(speed * t, 0, 0);
    if (std::fmod(t + 1e-9, 0.1) < dt) {  // a GPS fix at 10 Hz
      prev_fix = fix;
      fix = truth + Vec3(n(rng), n(rng), 0);
      tracker::Fix f{++seq, t, fix, sigma};
      f.velocity = Vec3(speed + kDoppler * n(rng) / sigma, kDoppler * n(rng) / sigma, 0);  // as a receiver gives it
      f.velocity_sigma = kDoppler;
      filter.add(f);
    }
    RtFrame frame;
    if (variant == 0) {  // raw: the fix, heading from the last two fixes
      const Vec3 d = fix - prev_fix;
      frame.origin = fix;
      frame.heading = std::atan2(d.y(), d.x());
      frame.velocity = d / 0.1;
    } else if (variant == 1) {  // trailer on raw fixes
      frame = trailer.update(fix, Vec3(speed, 0, 0), dt);
    } else if (variant == 2) {  // trailer on the tracker's estimate
      const auto e = filter.estimate_at(t);
      frame = trailer.update(e->position, e->velocity, dt);
    } else {  // tracker estimate, smoothed RT, trailer: as the executor flies it
      const auto e = filter.estimate_at(t);
      if (t < dt) smoother.reset(e->position, e->velocity);
      const Vec3& o = smoother.update(e->position, e->velocity, dt);
      frame = trailer.update(o, smoother.velocity(), dt);
    }
    ShotReference ref;
    ref.position = frame.origin + yaw_rotation(frame.heading) * Vec3(0, y0, 3);
    ref.velocity = frame.velocity;
    const VelocityCommand cmd = ctl.update(p, 0, ref, 0, dt);
    Vec3 acc = (cmd.velocity - v) / 0.3;
    if (acc.norm() > 4.0) acc *= 4.0 / acc.norm();
    v += acc * dt;
    p += v * dt;
    a = acc;
    if (t > 5) {
      jerk_sq += ((a - prev_a) / dt).squaredNorm();
      ++count;
    }
    prev_a = a;
  }
  return {std::sqrt(jerk_sq / count)};
}

void print_smoothing() {
  const char* names[] = {"raw target offset", "trailer on raw fixes", "trailer on tracker estimate",
                         "tracker + RT smoother + trailer (as flown)"};
  double med[4];
  for (int variant = 0; variant < 4; ++variant) {
    std::vector<double> runs;
    for (unsigned seed = 1; seed <= 9; ++seed) runs.push_back(fly_lateral(variant, seed).rms);
    std::sort(runs.begin(), runs.end());
    med[variant] = runs[runs.size() / 2];
  }
  std::cout << "\nLateral shot (y_0 = -20 m) on a target at 3 m/s with GPS sigma 1.5 m at 10 Hz, 9 seeds, median drone "
               "jerk RMS:\n";
  for (int variant = 0; variant < 4; ++variant) {
    std::cout << "  " << names[variant] << ": " << med[variant] << " m/s^3  (raw / this = " << med[0] / med[variant]
              << "x)\n";
  }
  std::cout << std::endl;
}

}  // namespace
}  // namespace cf::executor

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  cf::executor::print_smoothing();
  return 0;
}
