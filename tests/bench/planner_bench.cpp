// Benchmark of the mission planner (run: docs/benchmarks.md): plan_mission on random missions of
// S shots for D drones (ground/planner/tests/random_missions.hpp: 100 shots on 10 events), reporting
// the wall time, whether the branch and bound finished (optimal), the share of shots covered and the
// planned conflicts found; 100 x 10 also without the conflict check, side by side.
#include <benchmark/benchmark.h>

#include <random>

#include "cf/common/mission/mission_loader.hpp"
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
  if (state.range(2) == 0) settings.conflict_separation = 0.0;  // without the conflict check, to compare
  double covered = 0, optimal = 0, conflicts = 0;
  for (auto _ : state) {
    auto plan = plan_mission(*load.mission, settings);
    benchmark::DoNotOptimize(plan);
    if (plan) {
      covered = static_cast<double>(plan->score.covered_shots) / shots;
      optimal = plan->optimal ? 1 : 0;
      conflicts = static_cast<double>(plan->conflicts.size());
    }
  }
  state.counters["covered"] = covered;
  state.counters["optimal"] = optimal;
  state.counters["conflicts"] = conflicts;
}
// Third argument: 1 with the plan's conflict check (the default), 0 without.
BENCHMARK(BM_PlanMission)
    ->Args({8, 4, 1})
    ->Args({25, 5, 1})
    ->Args({50, 10, 1})
    ->Args({100, 10, 1})
    ->Args({100, 10, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace cf::planner

BENCHMARK_MAIN();
