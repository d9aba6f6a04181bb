#include "cf/scheduler/landing_site.hpp"

#include <gtest/gtest.h>

namespace cf::scheduler {
namespace {

// Home 60 m west of the drone; a field 50 m east, but behind a wall of a no-fly zone.
SafetyMap field_behind_a_wall() {
  SafetyMap m;
  m.landing_sites = {{-60, 0, 0}, {50, 0, 0}};
  m.no_fly_zones = {{"wall", {{20, -100, 0}, {25, -100, 0}, {25, 100, 0}, {20, 100, 0}}, 0.0, 120.0}};
  return m;
}

TEST(LandingSite, TheNearestInAStraightLineLosesWhenTheWayIsLonger) {
  // Arrange: the field is 50 m away as the crow flies, but the way round the wall is over 200 m.
  const SafetyMap m = field_behind_a_wall();
  // Act
  const auto choice = closest_reachable_landing_site(m, {0, 0, 15}, 500.0, 3.0);
  // Assert: home, 60 m straight back, at the drone's height.
  ASSERT_TRUE(choice.ok()) << choice.error().message;
  EXPECT_EQ(choice->site, 0u);
  EXPECT_NEAR(choice->length, 60.0, 1e-9);
  EXPECT_NEAR((choice->path.back() - Vec3(-60, 0, 15)).norm(), 0.0, 1e-9);
}

TEST(LandingSite, WithoutAWallTheNearestSiteWins) {
  SafetyMap m = field_behind_a_wall();
  m.no_fly_zones.clear();
  const auto choice = closest_reachable_landing_site(m, {0, 0, 15}, 500.0, 3.0);
  ASSERT_TRUE(choice.ok());
  EXPECT_EQ(choice->site, 1u);
  EXPECT_NEAR(choice->length, 50.0, 1e-9);
}

TEST(LandingSite, OutOfRangeOrWalledInIsAnErrorThatSaysSo) {
  const SafetyMap m = field_behind_a_wall();
  const auto short_range = closest_reachable_landing_site(m, {0, 0, 15}, 40.0, 3.0);
  ASSERT_FALSE(short_range.ok());
  EXPECT_EQ(short_range.error().message, "no landing site within 40 m of flight: the nearest is 60 m away");
  SafetyMap none;
  EXPECT_EQ(closest_reachable_landing_site(none, {0, 0, 15}, 500.0, 3.0).error().message,
            "the plan has no landing site");
}

}  // namespace
}  // namespace cf::scheduler
