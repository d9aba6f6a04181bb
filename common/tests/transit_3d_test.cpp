#include "cf/common/planning/transit_3d.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace cf {
namespace {

// Independent geometry (not the planner's FCL): the distance from a point to a zone's prism, from the
// horizontal distance to its polygon and the vertical distance to its floor and ceiling.
double horizontal_distance(const Vec2& q, const std::vector<Vec3>& poly) {
  bool in = false;
  double d = 1e18;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i].head<2>(), b = poly[j].head<2>();
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
    const Vec2 ab = b - a;
    const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + t * ab - q).norm());
  }
  return in ? 0.0 : d;
}

double distance_to_zone(const Vec3& p, const NoFlyZone& z) {
  const double h = horizontal_distance(p.head<2>(), z.polygon);
  const double v = std::max({0.0, z.floor - p.z(), p.z() - z.ceiling});
  return std::hypot(h, v);
}

// The closest any point of the path (every 10 cm) comes to any zone.
double closest_to_zones(const std::vector<Vec3>& path, const MapSpec& map) {
  double closest = 1e18;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double n = std::ceil((path[i + 1] - path[i]).norm() / 0.1);
    for (double k = 0; k <= n; ++k) {
      const Vec3 p = path[i] + (k / n) * (path[i + 1] - path[i]);
      for (const auto& z : map.no_fly_zones) closest = std::min(closest, distance_to_zone(p, z));
    }
  }
  return closest;
}

NoFlyZone box(double x0, double x1, double y0, double y1, double floor, double ceiling) {
  return {"box", {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}}, floor, ceiling};
}

// A 200 x 200 m fence round x in [-50, 150], y in [-100, 100], and a zone right across it at x in
// [40, 60]: the way from x = 0 to x = 100 is under it or over it, never round it.
MapSpec across_the_fence(double floor, double ceiling) {
  MapSpec map;
  map.geofence = {{-50, -100, 0}, {150, -100, 0}, {150, 100, 0}, {-50, 100, 0}};
  map.no_fly_zones.push_back(box(40, 60, -120, 120, floor, ceiling));
  return map;
}

TEST(Transit3d, PassesUnderABridgeTheTwoDimensionalPlannerCannotGoRound) {
  // Arrange: a deck from 9 to 12 m; the band up to 14 m, so over it (15 m with the 3 m margin) is out.
  const MapSpec map = across_the_fence(9, 12);
  const AirspaceMap air(map, PathPlannerSettings{3.0});
  Transit3dSettings s;
  s.max_altitude = 14;
  const Vec3 from(0, 0, 10), to(100, 0, 10);
  // Act
  const auto flat = air.plan(from, to);
  const auto path = plan_transit_3d(air, map, from, to, s);
  // Assert: no way round in 2-D; in 3-D under the deck (at most 6 m there), the margin kept, and not
  // much longer than the straight line (100 m) with the dive (about 2 x 4 m down and up).
  EXPECT_FALSE(flat.ok());
  ASSERT_TRUE(path.ok()) << path.error().message;
  EXPECT_GE(closest_to_zones(*path, map), 3.0 - 0.05);
  double lowest_under = 1e9;
  for (std::size_t i = 0; i + 1 < path->size(); ++i) {
    for (double u = 0; u <= 1.0; u += 0.01) {
      const Vec3 p = (*path)[i] + u * ((*path)[i + 1] - (*path)[i]);
      if (p.x() > 40 && p.x() < 60) lowest_under = std::min(lowest_under, 6.0 - p.z());
    }
  }
  EXPECT_GE(lowest_under, -0.05);  // under the deck less its margin, all the way across
  EXPECT_LT(path_length(*path), 115.0);
  std::printf("under the bridge: %.1f m in %zu points, %.2f m below the deck's margin at worst\n", path_length(*path),
              path->size(), lowest_under);
}

TEST(Transit3d, ClimbsOverALowBuildingAndComesDownOnTheOtherSide) {
  // Arrange: a building up to 15 m across the fence; ends at 10 m; the band up to 40 m.
  const MapSpec map = across_the_fence(0, 15);
  const AirspaceMap air(map, PathPlannerSettings{3.0});
  const Vec3 from(0, 0, 10), to(100, 0, 10);
  // Act
  const auto path = plan_transit_3d(air, map, from, to, Transit3dSettings{});
  // Assert: over the roof with the margin (18 m or more above it), back down at the goal.
  ASSERT_TRUE(path.ok()) << path.error().message;
  EXPECT_GE(closest_to_zones(*path, map), 3.0 - 0.05);
  EXPECT_TRUE(path->back().isApprox(to));
  EXPECT_LT(path_length(*path), 100.0 + 2 * 8.0 + 10.0);  // the climb and descent, a little slack
}

TEST(Transit3d, OnTwoDimensionalMapsItIsWithinTenPercentOfTheExactPlanner) {
  // Arrange: 10 random maps of 2-4 full-height square zones (10-30 m) between two ends at 10 m; the band
  // 5-15 m, which they rise above: going round is the only way, and the 2-D planner's is the shortest.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-30, 30), size(10, 30);
  int compared = 0, detours = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    MapSpec map;
    const int zones = 2 + static_cast<int>(rng() % 3);
    for (int z = 0; z < zones; ++z) {
      const double cx = u(rng), cy = u(rng), half = size(rng) / 2;
      map.no_fly_zones.push_back(box(cx - half, cx + half, cy - half, cy + half, 0, 200));
    }
    const AirspaceMap air(map, PathPlannerSettings{3.0});
    const Vec3 from(-70, u(rng), 10), to(70, u(rng), 10);
    Transit3dSettings s;
    s.min_altitude = 5;
    s.max_altitude = 15;
    // Act
    const auto exact = air.plan(from, to);
    const auto path = plan_transit_3d(air, map, from, to, s);
    if (!exact.ok()) continue;
    // Assert
    ASSERT_TRUE(path.ok()) << "trial " << trial << ": " << path.error().message;
    EXPECT_GE(closest_to_zones(*path, map), 3.0 - 0.05) << "trial " << trial;
    EXPECT_LE(path_length(*path), 1.10 * path_length(*exact)) << "trial " << trial;
    worst = std::max(worst, path_length(*path) / path_length(*exact));
    ++compared;
    detours += exact->size() > 2 ? 1 : 0;
  }
  EXPECT_GE(compared, 8);
  EXPECT_GE(detours, 5);  // the zones are in the way
  std::printf("2-D maps: %d compared (%d round zones), the longest %.3f times the exact planner's\n", compared,
              detours, worst);
}

}  // namespace
}  // namespace cf
