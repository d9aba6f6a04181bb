#include "cf/common/planning/path_planner.hpp"

#include <gtest/gtest.h>

#include <random>

namespace cf {
namespace {

// Independent 2-D geometry for checking the planner's paths (not the planner's own FCL check).
double cross2(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}
double point_seg(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
bool cross_segs(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return ((cross2(b - a, c - a) > 0) != (cross2(b - a, d - a) > 0)) &&
         ((cross2(d - c, a - c) > 0) != (cross2(d - c, b - c) > 0));
}
bool inside(const std::vector<Vec3>& poly, const Vec2& q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 a = poly[i].head<2>(), b = poly[j].head<2>();
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}
// Horizontal distance from segment ab to a polygon (0 when it enters it).
double distance_to_polygon(const Vec2& a, const Vec2& b, const std::vector<Vec3>& poly) {
  if (inside(poly, a) || inside(poly, b)) return 0.0;
  double d = 1e18;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 c = poly[i].head<2>(), e = poly[(i + 1) % poly.size()].head<2>();
    if (cross_segs(a, b, c, e)) return 0.0;
    d = std::min({d, point_seg(a, c, e), point_seg(b, c, e), point_seg(c, a, b), point_seg(e, a, b)});
  }
  return d;
}

NoFlyZone square(const std::string& id, double cx, double cy, double half, double floor = 0, double ceiling = 120) {
  return {id,
          {{cx - half, cy - half, 0}, {cx + half, cy - half, 0}, {cx + half, cy + half, 0}, {cx - half, cy + half, 0}},
          floor,
          ceiling};
}

TEST(PathPlanner, AClearLegIsStraight) {
  const AirspaceMap air(MapSpec{}, PathPlannerSettings{});
  const auto p = air.plan({0, 0, 10}, {50, 20, 15});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->size(), 2u);
}

TEST(PathPlanner, GoesAroundASquareZoneByItsShortestWay) {
  // A 20 m square zone between the ends; margin 3 m: the graph corners sit 3.85 m (1.25 x the margin
  // + 0.1) out from both sides, at (+-13.85, +-13.85). Shortest: two legs of hypot(16.15, 13.85) and
  // one of 27.7 m along the far side.
  MapSpec map;
  map.no_fly_zones.push_back(square("z", 0, 0, 10));
  const AirspaceMap air(map, PathPlannerSettings{3.0});
  const auto p = air.plan({-30, 0, 10}, {30, 0, 10});
  ASSERT_TRUE(p.ok()) << p.error().message;
  ASSERT_EQ(p->size(), 4u);
  EXPECT_NEAR(path_length(*p), 2 * std::hypot(16.15, 13.85) + 27.7, 0.01);
  for (std::size_t i = 1; i < p->size(); ++i) {
    EXPECT_GE(distance_to_polygon((*p)[i - 1].head<2>(), (*p)[i].head<2>(), map.no_fly_zones[0].polygon), 3.0);
  }
}

TEST(PathPlanner, FliesOverAZoneWhoseCeilingIsBelow) {
  MapSpec map;
  map.no_fly_zones.push_back(square("low", 0, 0, 10, 0, 5));  // up to 5 m; the leg at 10 m, margin 3
  const AirspaceMap air(map, PathPlannerSettings{3.0});
  const auto p = air.plan({-30, 0, 10}, {30, 0, 10});
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p->size(), 2u);
  EXPECT_FALSE(air.segment_is_free({-30, 0, 7}, {30, 0, 7}));  // 2 m above it: inside the margin
}

TEST(PathPlanner, GoesAroundAZoneThatLiesBetweenTheEndsHeights) {
  // Arrange: a deck from 15 to 18 m between ends at 10 and 30 m: neither end's height meets it, but the
  // straight climb from one to the other goes through it.
  MapSpec map;
  map.no_fly_zones.push_back(square("deck", 0, 0, 10, 15, 18));
  const AirspaceMap air(map, PathPlannerSettings{3.0});
  ASSERT_FALSE(air.segment_is_free({-30, 0, 10}, {30, 0, 30}));
  // Act
  const auto p = air.plan({-30, 0, 10}, {30, 0, 30});
  // Assert: round the deck, every segment of the path as flown (heights linear along it) clear
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_GE(p->size(), 3u);
  for (std::size_t i = 1; i < p->size(); ++i) {
    EXPECT_GE(distance_to_polygon((*p)[i - 1].head<2>(), (*p)[i].head<2>(), map.no_fly_zones[0].polygon), 3.0);
    EXPECT_TRUE(air.segment_is_free((*p)[i - 1], (*p)[i]));
  }
}

TEST(PathPlanner, AnEndInAZoneOrWalledInIsAnErrorWithTheReason) {
  MapSpec map;
  map.no_fly_zones.push_back(square("z", 0, 0, 10));
  const AirspaceMap air(map, PathPlannerSettings{3.0});
  const auto in = air.plan({-30, 0, 10}, {0, 0, 10});
  ASSERT_FALSE(in.ok());
  EXPECT_EQ(in.error().message, "the goal is inside a no-fly zone's margin or outside the geofence");
  // A fence that leaves no way past the zone.
  map.geofence = {{-40, -12, 0}, {40, -12, 0}, {40, 12, 0}, {-40, 12, 0}};
  const AirspaceMap walled(map, PathPlannerSettings{3.0});
  const auto none = walled.plan({-30, 0, 10}, {30, 0, 10});
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("walled in"), std::string::npos);
}

TEST(PathPlanner, StaysInsideAConcaveGeofence) {
  // An L-shaped fence: from the bottom-right arm to the top-left arm the path turns at the inner corner.
  MapSpec map;
  map.geofence = {{0, 0, 0}, {100, 0, 0}, {100, 30, 0}, {30, 30, 0}, {30, 100, 0}, {0, 100, 0}};
  const AirspaceMap air(map, PathPlannerSettings{3.0});
  const auto p = air.plan({90, 15, 10}, {15, 90, 10});
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->size(), 3u);
  for (const auto& q : *p) EXPECT_TRUE(inside(map.geofence, q.head<2>()));
  // The turn is 3.85 m from both edges at the inner corner (30, 30), on the fence's side.
  EXPECT_NEAR((*p)[1].x(), 26.15, 0.01);
  EXPECT_NEAR((*p)[1].y(), 26.15, 0.01);
}

TEST(PathPlanner, NoSegmentOfAnyPathCrossesAZoneOnRandomMaps) {
  // 50 random maps of 1-6 zones (squares and triangles, 5-25 m), random ends outside them: every path
  // found keeps the margin from every zone by the independent geometry above.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-100, 100), size(5, 25);
  int paths = 0, detours = 0;
  for (int trial = 0; trial < 50; ++trial) {
    MapSpec map;
    const int zones = 1 + static_cast<int>(rng() % 6);
    for (int z = 0; z < zones; ++z) {
      const double cx = u(rng) * 0.6, cy = u(rng) * 0.6, s = size(rng);
      if (z % 2 == 0) {
        map.no_fly_zones.push_back(square("z", cx, cy, s / 2));
      } else {
        map.no_fly_zones.push_back({"t", {{cx - s, cy - s / 2, 0}, {cx + s, cy - s, 0}, {cx, cy + s, 0}}, 0, 120});
      }
    }
    const AirspaceMap air(map, PathPlannerSettings{3.0});
    const Vec3 a(u(rng), u(rng), 10), b(u(rng), u(rng), 20);
    if (!air.point_is_free(a) || !air.point_is_free(b)) continue;
    const auto p = air.plan(a, b);
    if (!p.ok()) continue;  // walled in: allowed, but not to be wrong
    ++paths;
    detours += p->size() > 2 ? 1 : 0;
    for (std::size_t i = 1; i < p->size(); ++i) {
      for (const auto& z : map.no_fly_zones) {
        EXPECT_GE(distance_to_polygon((*p)[i - 1].head<2>(), (*p)[i].head<2>(), z.polygon), 3.0 - 1e-6)
            << "trial " << trial << " segment " << i;
      }
    }
  }
  EXPECT_GE(paths, 40);
  EXPECT_GE(detours, 10);  // the maps are real obstacles
}

}  // namespace
}  // namespace cf
