// Benchmark of one collision-avoidance step (run: docs/benchmarks.md): CollisionAvoider::step for one
// drone among N neighbours, each an ORCA plane, the closest-approach check and the LP. Two crowds:
//  - Converging: the neighbours on a 30 m circle round the drone, all flying at the centre at 4 m/s
//    (every plane binds, the LP is feasible);
//  - BoxedIn: the neighbours 6 m round the drone, closing at 3 m/s (no velocity keeps every plane: the
//    least-violation fallback runs, the step's worst case).
// items_per_second counts neighbours, so its inverse is the cost per neighbour.
#include <benchmark/benchmark.h>

#include <cmath>

#include "cf/collision_avoidance/collision_avoider.hpp"

namespace cf::avoidance {
namespace {

void crowd(benchmark::State& state, double radius, double speed) {
  const auto n = static_cast<std::size_t>(state.range(0));
  CollisionAvoider avoider(AvoidanceSettings{});
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * kPi * static_cast<double>(i) / static_cast<double>(n) + 0.1;
    const Vec3 p(radius * std::cos(a), radius * std::sin(a), 10.0 + 0.5 * std::sin(3 * a));
    avoider.on_neighbour("n" + std::to_string(i),
                         {p, -speed * Vec3(std::cos(a), std::sin(a), 0), 0.0, FlightState::FlyingAuto});
  }
  VehicleState own;
  own.drone_id = "own";
  own.position = Vec3(0, 0, 10);
  own.velocity = Vec3(2, 0, 0);
  own.flight_state = FlightState::FlyingAuto;
  double now = 0.05;
  bool active = false;
  for (auto _ : state) {
    const AvoidanceDecision d = avoider.step(own, Vec3(2, 0, 0), AvoidanceRole::Transit, now);
    active = d.active;
    benchmark::DoNotOptimize(d);
  }
  if (!active) state.SkipWithError("the crowd is not a conflict");
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void BM_AvoidanceStepConverging(benchmark::State& state) {
  crowd(state, 30.0, 4.0);
}
void BM_AvoidanceStepBoxedIn(benchmark::State& state) {
  crowd(state, 6.0, 3.0);
}
BENCHMARK(BM_AvoidanceStepConverging)->Arg(1)->Arg(3)->Arg(7)->Arg(19)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AvoidanceStepBoxedIn)->Arg(3)->Arg(7)->Arg(19)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cf::avoidance

BENCHMARK_MAIN();
