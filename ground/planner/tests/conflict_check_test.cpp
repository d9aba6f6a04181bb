#include "cf/planner/conflict_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "cf/planner/planner.hpp"
#include "mission_text.hpp"

namespace cf::planner {
namespace {

// Two fly-through shots on one line in opposite directions at 4 m/s, from x = -30 and x = 30 at t = 40:
// their references meet at x = 0 at t = 47.5; 5 m apart from 46.875 to 48.125 s. At 55 each flies home
// along the same line at 4 m/s (cruise 0.8 x 5): they meet again at x = 0 at 62.5.
std::string head_on(double y_offset) {
  const std::string shot =
      "type: fly-through, start: {event: GO}, duration: 15, st: {type: none}, "
      "params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}";
  const std::string y = std::to_string(y_offset);
  return fixtures::mission_text("  - {id: west, home: {x: -34, y: 0}}\n  - {id: east, home: {x: 34, y: " + y + "}}\n",
                                "  - {id: GO, expected_at: 40}\n",
                                "  - {id: eastbound, drone: west, " + shot +
                                    ", rt: {mode: virtual-traj, path: [{x: -30, y: 0}, {x: 30, y: 0}], speed: 4}}\n"
                                    "  - {id: westbound, drone: east, " +
                                    shot + ", rt: {mode: virtual-traj, path: [{x: 30, y: " + y + "}, {x: -30, y: " + y +
                                    "}], speed: 4}}\n");
}

TEST(PlannedConflicts, TwoReferencesMeetingHeadOnAreOneConflictWhereAndWhenTheyMeet) {
  // Arrange
  const Mission m = fixtures::load(head_on(0.0));
  // Act
  const auto plan = plan_mission(m, PlannerSettings{});
  // Assert
  ASSERT_TRUE(plan) << plan.error().message;
  ASSERT_EQ(plan->conflicts.size(), 2u);
  const PlannedConflict& c = plan->conflicts[0];
  EXPECT_EQ(c.first, "west");
  EXPECT_EQ(c.second, "east");
  EXPECT_EQ(c.first_action, "eastbound");
  EXPECT_EQ(c.second_action, "westbound");
  EXPECT_NEAR(c.at, 47.5, 0.2);
  EXPECT_NEAR(c.min_distance, 0.0, 1.7);  // sampled every 0.2 s at 8 m/s closing
  EXPECT_NEAR(c.where.x(), 0.0, 1.0);
  EXPECT_NEAR(c.where.z(), 10.0, 0.5);
  EXPECT_NEAR(c.start, 46.875, 0.25);
  EXPECT_NEAR(c.end, 48.125, 0.25);
  EXPECT_EQ(plan->conflicts[1].first_action, "go-to-home");
  EXPECT_EQ(plan->conflicts[1].second_action, "go-to-home");
  EXPECT_NEAR(plan->conflicts[1].at, 62.5, 0.5);
  ASSERT_FALSE(plan->warnings.empty());
  const auto warning = std::find_if(plan->warnings.begin(), plan->warnings.end(), [](const std::string& w) {
    return w.find("planned conflict: west (eastbound) and east (westbound) come within") != std::string::npos;
  });
  EXPECT_NE(warning, plan->warnings.end());
}

TEST(PlannedConflicts, ParallelReferencesFurtherApartThanTheSeparationAreNone) {
  const auto plan = plan_mission(fixtures::load(head_on(6.0)), PlannerSettings{});
  ASSERT_TRUE(plan);
  EXPECT_TRUE(plan->conflicts.empty());
}

TEST(PlannedTrajectory, HoversBetweenActionsAndIsOnTheGroundBeforeAndAfter) {
  const Mission m = fixtures::load(head_on(0.0));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_TRUE(plan);
  const DronePlan& west = plan->plans[0];
  ASSERT_EQ(west.drone_id, "west");
  const PlannedTrajectory track(west, m, m.drones[0].home);
  EXPECT_FALSE(track.position(-1.0));
  // Climbing at 2 m/s from t = 0: 5 m up at t = 2.5.
  ASSERT_TRUE(track.position(2.5));
  EXPECT_NEAR(track.position(2.5)->z(), 5.0, 1e-6);
  // Waiting at the shot's start for GO (t = 40): at x = -30, 10 m up.
  ASSERT_TRUE(track.position(30.0));
  EXPECT_NEAR(track.position(30.0)->x(), -30.0, 1e-6);
  EXPECT_NEAR(track.position(30.0)->z(), 10.0, 1e-6);
  EXPECT_EQ(track.action_at(30.0), "go-to-eastbound");
  // Half-way through the shot: x = -30 + 4 * 7.5 = 0.
  EXPECT_NEAR(track.position(47.5)->x(), 0.0, 1e-6);
  EXPECT_FALSE(track.position(track.end() + 1.0));
}

}  // namespace
}  // namespace cf::planner
