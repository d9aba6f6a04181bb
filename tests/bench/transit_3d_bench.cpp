// 3-D transit (issue 17): 50 random maps of bridges, low buildings and full-height zones between two
// ends; for each query, side by side in one run, RRT* stopped at its first path (then shortened) and
// RRT* given its 0.5 s: query time, length, the length against the exact 2-D planner's where that one
// finds a path (full-height zones only: the map is 2-D), and every path checked against the zones with
// the AirspaceMap's own segment test. Prints medians and p99 (docs/benchmarks.md, "3-D transit").
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "cf/common/planning/transit_3d.hpp"

namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

cf::NoFlyZone box(double cx, double cy, double half, double floor, double ceiling) {
  return {"z",
          {{cx - half, cy - half, 0}, {cx + half, cy - half, 0}, {cx + half, cy + half, 0}, {cx - half, cy + half, 0}},
          floor,
          ceiling};
}

struct Mode {
  const char* name;
  bool first;
  std::vector<double> ms, ratio_2d;
  int found = 0, not_free = 0;
};

}  // namespace

int main() {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-40, 40), size(10, 30), deck(6, 20);
  std::vector<Mode> modes{{"first path, shortened", true, {}, {}}, {"RRT* for 0.5 s, shortened", false, {}, {}}};
  int maps = 0, two_d = 0;
  for (int trial = 0; maps < 50 && trial < 500; ++trial) {
    cf::MapSpec map;
    map.geofence = {{-100, -100, 0}, {100, -100, 0}, {100, 100, 0}, {-100, 100, 0}};
    const bool flat = trial % 3 == 0;  // a third of the maps are 2-D (full-height zones)
    const int zones = 2 + static_cast<int>(rng() % 4);
    for (int z = 0; z < zones; ++z) {
      const double floor = flat || rng() % 2 ? 0.0 : deck(rng);  // a bridge's deck, or a building from the ground
      const double ceiling = flat ? 200.0 : floor + 2.0 + deck(rng) / 2;
      map.no_fly_zones.push_back(box(u(rng), u(rng), size(rng) / 2, floor, ceiling));
    }
    const cf::AirspaceMap air(map, cf::PathPlannerSettings{3.0});
    const cf::Vec3 from(-80, u(rng), 10), to(80, u(rng), 10);
    if (!air.point_is_free(from) || !air.point_is_free(to) || air.segment_is_free(from, to)) continue;
    ++maps;
    const auto exact = flat ? air.plan(from, to) : cf::Result<std::vector<cf::Vec3>>(cf::make_error("3-D map"));
    if (exact.ok()) ++two_d;
    for (auto& m : modes) {
      cf::Transit3dSettings s;
      s.min_altitude = 2;
      s.max_altitude = 60;
      s.first_solution = m.first;
      const auto t0 = std::chrono::steady_clock::now();
      const auto path = cf::plan_transit_3d(air, map, from, to, s);
      m.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (!path.ok()) continue;
      ++m.found;
      for (std::size_t i = 0; i + 1 < path->size(); ++i)
        m.not_free += air.segment_is_free((*path)[i], (*path)[i + 1]) ? 0 : 1;
      if (exact.ok()) m.ratio_2d.push_back(cf::path_length(*path) / cf::path_length(*exact));
    }
  }
  std::printf("%d maps with the straight line blocked (%d of them 2-D with an exact path)\n", maps, two_d);
  std::printf("| mode | found | query median ms | p99 ms | length / exact 2-D: median | worst | segments not free |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& m : modes) {
    std::printf("| %s | %d/%d | %.1f | %.1f | %.3f | %.3f | %d |\n", m.name, m.found, maps, percentile(m.ms, 0.5),
                percentile(m.ms, 0.99), percentile(m.ratio_2d, 0.5), percentile(m.ratio_2d, 1.0), m.not_free);
  }
}
