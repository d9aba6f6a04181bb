// Benchmark of the mission planner (run: docs/benchmarks.md): plan_mission on random missions of
// S shots for D drones (ground/planner/tests/random_missions.hpp: 100 shots on 10 events), reporting
// the wall time, the nodes the branch and bound visited, whether it finished (optimal) and the share of
// shots covered.
#include <benchmark/benchmark.h>

#include <random>

#include "cf/common/mission_loader.hpp"
#include "cf/planner/planner.hpp"
#include "random_missions.hpp"

namespace cf::planner {
namespace {

void BM_PlanMission(benchmark::State& state) {
  const int shots = static_cast<int>(state.range(0)), drones = static_cast<int>(state.range(1));
  std::mt19937 rng(7);
  const auto load = load_mission_text(random_mission_text(rng, drones, shots, std::max(2, shots / 10)), "bench.yaml");
  if (!load.mission) {
    state.SkipWithError("the random mission does not load");
    return;
  }
  PlannerSettings settings;
  settings.allow_partial = true;
  double covered = 0, optimal = 0;
  for (auto _ : state) {
    auto plan = plan_mission(*load.mission, settings);
    benchmark::DoNotOptimize(plan);
    if (plan) {
      covered = static_cast<double>(plan->score.covered_shots) / shots;
      optimal = plan->optimal ? 1 : 0;
    }
  }
  state.counters["covered"] = covered;
  state.counters["optimal"] = optimal;
}
BENCHMARK(BM_PlanMission)->Args({8, 4})->Args({25, 5})->Args({50, 10})->Args({100, 10})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cf::planner

BENCHMARK_MAIN();
