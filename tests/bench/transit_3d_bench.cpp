// 3-D transit: 50 random maps of bridges, low buildings and full-height zones between two
// ends; for each query, side by side in one run, RRT* stopped at its first path (then shortened) and
// RRT* given 0.05 s (what the mission planner gives it) and 0.5 s: query time, length, the length against
// the exact 2-D planner's where that one finds a path (full-height zones only: the map is 2-D), and every
// path checked against the zones twice: with the AirspaceMap's own FCL segment test, and with this
// file's own geometry (segment-to-box distances). Prints medians and p99 (docs/benchmarks.md, "3-D transit").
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

// The bench's own geometry, independent of FCL: the distance from a segment to an axis-aligned box is
// convex along the segment (the distance to a convex set is a convex function of the point), so a
// golden-section search finds its minimum; the distance from a point to the box is exact.
struct Box {
  cf::Vec3 lo, hi;
};
double point_box_distance(const cf::Vec3& p, const Box& b) {
  return (b.lo - p).cwiseMax(p - b.hi).cwiseMax(cf::Vec3::Zero()).norm();
}
double segment_box_distance(const cf::Vec3& a, const cf::Vec3& b, const Box& box) {
  const auto at = [&](double t) { return point_box_distance(a + t * (b - a), box); };
  constexpr double kGolden = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 80; ++i) {
    const double m1 = hi - kGolden * (hi - lo), m2 = lo + kGolden * (hi - lo);
    if (at(m1) < at(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({at(0.0), at(1.0), at(0.5 * (lo + hi))});
}

struct Mode {
  const char* name;
  bool first;
  std::vector<double> ms, ratio_2d;
  double time_limit = 0.5;
  int found = 0, not_free = 0, too_close = 0;
};

}  // namespace

int main() {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-40, 40), size(10, 30), deck(6, 20);
  std::vector<Mode> modes{{"first path, shortened", true, {}, {}, 0.5},
                          {"RRT* for 0.05 s, shortened (the mission planner's)", false, {}, {}, 0.05},
                          {"RRT* for 0.5 s, shortened", false, {}, {}, 0.5}};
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
    std::vector<Box> boxes;
    for (const auto& z : map.no_fly_zones)
      boxes.push_back({{z.polygon[0].x(), z.polygon[0].y(), z.floor}, {z.polygon[2].x(), z.polygon[2].y(), z.ceiling}});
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
      s.time_limit = m.time_limit;
      const auto t0 = std::chrono::steady_clock::now();
      const auto path = cf::plan_transit_3d(air, map, from, to, s);
      m.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      if (!path.ok()) continue;
      ++m.found;
      for (std::size_t i = 0; i + 1 < path->size(); ++i) {
        const cf::Vec3 &a = (*path)[i], &b = (*path)[i + 1];
        m.not_free += air.segment_is_free(a, b) ? 0 : 1;
        // Independently: 3 m from every box (1 mm for the search's precision), 3 m inside the fence, in the band.
        bool clear = std::max(a.cwiseAbs().head<2>().maxCoeff(), b.cwiseAbs().head<2>().maxCoeff()) <= 97.0 + 1e-9 &&
                     std::min(a.z(), b.z()) >= 2.0 - 1e-9 && std::max(a.z(), b.z()) <= 60.0 + 1e-9;
        for (const auto& box : boxes) clear = clear && segment_box_distance(a, b, box) >= 3.0 - 1e-3;
        m.too_close += clear ? 0 : 1;
      }
      if (exact.ok()) m.ratio_2d.push_back(cf::path_length(*path) / cf::path_length(*exact));
    }
  }
  std::printf("%d maps with the straight line blocked (%d of them 2-D with an exact path)\n", maps, two_d);
  std::printf(
      "| mode | found | query median ms | p99 ms | length / exact 2-D: median | worst | segments not free (FCL) | "
      "segments within 3 m of a box or the fence (own geometry) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const auto& m : modes) {
    std::printf("| %s | %d/%d | %.1f | %.1f | %.3f | %.3f | %d | %d |\n", m.name, m.found, maps, percentile(m.ms, 0.5),
                percentile(m.ms, 0.99), percentile(m.ratio_2d, 0.5), percentile(m.ratio_2d, 1.0), m.not_free,
                m.too_close);
  }
}
