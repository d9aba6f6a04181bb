#include "cf/planner/replan.hpp"

#include <gtest/gtest.h>

#include "mission_text.hpp"

namespace cf::planner {
namespace {
using namespace fixtures;  // NOLINT(google-build-using-namespace): this component's test missions

// GO at 30 s: "a" then "b" right after it, and "c" far east; LATE at 120 s: "late".
Mission three_shots_and_a_late_one() {
  return load(mission_text(kTwoDrones, "  - {id: GO, expected_at: 30}\n  - {id: LATE, expected_at: 120}\n",
                           lateral("a", "{event: GO}", 0) + lateral("b", "{after: a}", 30) +
                               lateral("c", "{event: GO}", 200) + lateral("late", "{event: LATE}", 0)));
}

TEST(RemainingMission, KeepsTheChainedShotsTimeAndTheRaisedEventsRealTime) {
  // Arrange: GO happened at 33 s, not 30; "b" was planned to start at 40 s (right after "a").
  const Mission m = three_shots_and_a_late_one();
  ReplanRequest r;
  r.now = 125.0;
  r.shots = {"b", "late"};
  r.planned_start = {{"b", 40.0}, {"late", 120.0}};
  r.raised = {{"GO", 33.0}};
  r.drones["d2"] = DroneStart{{7, 8, 9}, 130.0, false, 0.6};
  // Act
  const Mission left = remaining_mission(m, r);
  // Assert: "b" hangs from GO with the delay of its planned time (40 - 30), GO at its real time, LATE
  // (not raised, overdue) no earlier than now; only d2, taking off where it landed, with its charge.
  ASSERT_EQ(left.shots.size(), 2u);
  EXPECT_EQ(left.shots[0].id, "b");
  EXPECT_EQ(left.shots[0].start_event, "GO");
  EXPECT_TRUE(left.shots[0].after.empty());
  EXPECT_DOUBLE_EQ(left.shots[0].start_delay, 10.0);
  EXPECT_DOUBLE_EQ(left.event("GO")->expected_at, 33.0);
  EXPECT_DOUBLE_EQ(left.event("LATE")->expected_at, 125.0);
  ASSERT_EQ(left.drones.size(), 1u);
  EXPECT_EQ(left.drones[0].id, "d2");
  EXPECT_EQ(left.drones[0].home, Vec3(7, 8, 9));
  EXPECT_DOUBLE_EQ(left.drones[0].battery, 0.6);
}

TEST(Replan, TheDroneStillFlyingTakesTheLostDronesShotAfterItsOwnWithoutTakingOffAgain) {
  // Arrange: d1 is gone at 35 s; d2 is flying "c" and will be free at its end, 40 s, at x = 230.
  const Mission m = three_shots_and_a_late_one();
  ReplanRequest r;
  r.now = 35.0;
  r.shots = {"late"};
  r.planned_start = {{"late", 120.0}};
  r.raised = {{"GO", 30.0}};
  r.drones["d2"] = DroneStart{{230, -10, 5}, 40.0, true, 0.8};
  // Act
  const auto plan = replan_mission(m, r, PlannerSettings{}, 2);
  // Assert
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  ASSERT_EQ(plan->plans.size(), 1u);
  const DronePlan& p = plan->plans[0];
  EXPECT_EQ(p.drone_id, "d2");
  EXPECT_EQ(p.revision, 2u);
  EXPECT_EQ(kinds(p), (std::vector{ActionKind::GoTo, ActionKind::Shoot, ActionKind::GoTo, ActionKind::Land}));
  EXPECT_DOUBLE_EQ(p.actions[0].planned_start, 40.0);
  EXPECT_NEAR((p.actions[0].navigation.waypoints.back() - Vec3(0, -10, 5)).norm(), 0.0, 1e-9);
  EXPECT_EQ(p.actions[1].shot.start_event, "LATE");
  EXPECT_TRUE(plan->uncovered.empty());
}

TEST(Replan, WhatCannotBeReachedIsReportedAndTheDroneStillGetsItsWayHome) {
  // "b" starts at 40 s at x = 30; d2 is free at 40 s but 200 m away.
  const Mission m = three_shots_and_a_late_one();
  ReplanRequest r;
  r.now = 35.0;
  r.shots = {"b"};
  r.planned_start = {{"b", 40.0}};
  r.raised = {{"GO", 30.0}};
  r.drones["d2"] = DroneStart{{230, -10, 5}, 40.0, true, 0.8};
  const auto plan = replan_mission(m, r, PlannerSettings{}, 2);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  ASSERT_EQ(plan->uncovered.size(), 1u);
  EXPECT_EQ(plan->uncovered[0].shot_id, "b");
  EXPECT_NE(plan->uncovered[0].reason.find("reaches its start at"), std::string::npos) << plan->uncovered[0].reason;
  EXPECT_EQ(kinds(plan->plans[0]), (std::vector{ActionKind::GoTo, ActionKind::Land}));
}

}  // namespace
}  // namespace cf::planner
