// A scheduler that starts while its drone flies (the process restarted): the plan the ground sent before
// is not flown, a fresh one is; without one it lands per policy. And what it tells the ground of itself.
#include <gtest/gtest.h>

#include "cf/scheduler/scheduler.hpp"
#include "scheduler_fixtures.hpp"

namespace cf::scheduler {
namespace {
using namespace fixtures;  // NOLINT(google-build-using-namespace): this file's own fixtures

VehicleState hovering_at(const Vec3& p) {
  VehicleState s = healthy(FlightState::FlyingAuto);
  s.position = p;
  return s;
}

// The plan the ground sent at t=0 (take-off, shot "a" on GO, home), with a landing site 30 m east.
DronePlan first_plan() {
  DronePlan p = plan_with({nav(0, ActionKind::TakeOff, {0, 0, 15}), shot(1, "a", "GO", 0),
                           nav(2, ActionKind::GoTo, {-60, 0, 15}), nav(3, ActionKind::Land, Vec3::Zero())});
  p.stamp = 0.0;
  p.safety.landing_sites = {{30, 0, 0}};
  p.safety.endurance = 1000.0;
  p.safety.cruise_speed = 5.0;
  return p;
}

// Restarted at t=40 s, 15 m up; the ground's durable plan of t=0 arrives first.
struct RestartedInFlight {
  explicit RestartedInFlight(SchedulerSettings settings = {}) : s("d1", settings, 40.0) {
    s.on_vehicle_state(hovering_at({0, 0, 15}), 40.1);
    s.on_plan(first_plan(), 40.1, out);
  }
  Scheduler s;
  SchedulerOutputs out;
};

TEST(Restart, APlanSentBeforeTheSchedulerStartedIsNotFlownAFreshOneIs) {
  // Arrange
  RestartedInFlight f;
  const auto stale = f.out;
  f.out = {};
  // Act: the ground's plan of what is left, sent at t=40.6 s (revision 2: from where it hovers).
  DronePlan left = plan_with({nav(0, ActionKind::GoTo, {10, 0, 15}), nav(1, ActionKind::Land, Vec3::Zero())});
  left.revision = 2;
  left.stamp = 40.6;
  f.s.on_plan(left, 40.7, f.out);
  // Assert: nothing ordered for the old plan, the reason says why; the fresh plan flies from its first action.
  EXPECT_TRUE(stale.orders.empty());
  EXPECT_TRUE(stale.actions.empty());
  EXPECT_FALSE(stale.flown_changed);
  EXPECT_EQ(f.s.report().revision, 2u);
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].action.id, "go-to-0");
  EXPECT_TRUE(f.out.flown_changed);
  EXPECT_EQ(f.s.flown_plan().actions.size(), 2u);
  EXPECT_DOUBLE_EQ(f.s.flown_plan().stamp, 40.6);
}

TEST(Restart, TheStalePlansReasonNamesItsRevisionAndTimes) {
  RestartedInFlight f;
  EXPECT_EQ(f.s.state(), SchedulerState::Idle);
  EXPECT_EQ(f.s.reason(),
            "started at t=40.0 s: plan revision 1 (sent at t=0.0 s) was for the stack that ran before; waiting for "
            "the ground's plan of what is left");
  EXPECT_EQ(f.s.report().revision, 0u);  // it flies none: the ground counts it as needing one
  EXPECT_DOUBLE_EQ(f.s.report().started_at, 40.0);
}

TEST(Restart, WithoutAFreshPlanWithinPlanWaitItLandsAtTheClosestSite) {
  // Arrange: plan_wait 10 s.
  SchedulerSettings settings;
  settings.plan_wait = 10.0;
  RestartedInFlight f(settings);
  // Act
  f.s.on_vehicle_state(hovering_at({0, 0, 15}), 49.9);
  f.s.tick(49.9, f.out);
  const bool waited = f.out.orders.empty();
  f.s.on_vehicle_state(hovering_at({0, 0, 15}), 50.1);
  f.s.tick(50.1, f.out);
  // Assert: at 10 s, to the site of the old plan's safety map (30 m east), then down.
  EXPECT_TRUE(waited);
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].message.rfind("restarted in flight and no plan from the ground within 10 s: ", 0), 0u)
      << f.out.alarms[0].message;
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].action.id, "emergency-go-to");
  EXPECT_NEAR((f.out.orders[0].action.navigation.waypoints.back() - Vec3(30, 0, 15)).norm(), 0.0, 1e-9);
  EXPECT_TRUE(f.out.flown_changed);
}

TEST(Restart, UnderTheLandPolicyItLandsAtOnce) {
  SchedulerSettings settings;
  settings.restart_policy = RestartPolicy::Land;
  RestartedInFlight f(settings);
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].message.rfind("restarted in flight (restart policy: land): ", 0), 0u);
}

TEST(Restart, OnTheGroundAStalePlanJustWaits) {
  Scheduler s("d1", SchedulerSettings{}, 40.0);
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 40.1);
  s.on_plan(first_plan(), 40.1, out);
  s.on_vehicle_state(healthy(), 100.0);
  s.tick(100.0, out);
  EXPECT_TRUE(out.orders.empty());
  EXPECT_TRUE(out.alarms.empty());
  EXPECT_EQ(s.state(), SchedulerState::Idle);
}

TEST(Restart, OrdersAreNumberedAfterTheOneTheExecutorHolds) {
  // Arrange: the executor still reports order 17 of the process before.
  RestartedInFlight f;
  ExecutorReport old;
  old.command_seq = 17;
  old.state = ActionState::Running;
  f.s.on_executor_report(old, 40.2, f.out);
  // Act
  DronePlan left = plan_with({nav(0, ActionKind::GoTo, {10, 0, 15})});
  left.revision = 2;
  left.stamp = 40.6;
  f.s.on_plan(left, 40.7, f.out);
  // Assert
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].seq, 18u);
}

TEST(Report, CarriesTheEventsAsFirstHeardInTimeOrderAndTheStart) {
  Scheduler s("d1", SchedulerSettings{}, -1.5);
  SchedulerOutputs out;
  s.on_event(event("LATER", 30.0), 30.1, out);
  s.on_event(event("GO", 12.0), 30.2, out);
  s.on_event(event("GO", 14.0), 30.3, out);  // a copy: the first time stands
  const SchedulerReport r = s.report();
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_EQ(r.events[0].id, "GO");
  EXPECT_DOUBLE_EQ(r.events[0].time, 12.0);
  EXPECT_EQ(r.events[1].id, "LATER");
  EXPECT_DOUBLE_EQ(r.started_at, -1.5);
  EXPECT_TRUE(out.status_changed);
}

TEST(Report, TheFlownPlanNumbersANewPlanAfterTheRunningAction) {
  // Arrange: flying action 1 (shot "a") of the first plan.
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(first_plan(), 0.0, out);
  s.on_vehicle_state(hovering_at({0, 0, 15}), 5.0);
  s.on_executor_report(done(out.orders.back(), 0, 5), 5.0, out);
  // Act: revision 2 sent at 6 s: one go-to.
  DronePlan next = plan_with({nav(0, ActionKind::GoTo, {5, 5, 15})});
  next.revision = 2;
  next.stamp = 6.0;
  out = {};
  s.on_plan(next, 6.0, out);
  // Assert: take-off, a, then the new go-to as action 2.
  const DronePlan flown = s.flown_plan();
  ASSERT_EQ(flown.actions.size(), 3u);
  EXPECT_EQ(flown.actions[1].id, "a");
  EXPECT_EQ(flown.actions[2].id, "go-to-0");
  EXPECT_EQ(flown.actions[2].index, 2u);
  EXPECT_EQ(flown.revision, 2u);
  EXPECT_TRUE(out.flown_changed);
}

TEST(Report, APlanThatFollowsAGoToTheDroneHasFinishedTakesOffAfterTheLandingItIsFlying) {
  // Arrange: the first plan's go-to is done and the drone is landing (action 2) ...
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), nav(1, ActionKind::GoTo, {20, 0, 10}),
                       nav(2, ActionKind::Land, Vec3::Zero())}),
            0.0, out);
  s.on_vehicle_state(hovering_at({0, 0, 10}), 3.0);
  s.on_executor_report(done(out.orders.back(), 0, 3), 3.0, out);
  s.on_vehicle_state(hovering_at({20, 0, 10}), 9.0);
  s.on_executor_report(done(out.orders.back(), 3, 9), 9.0, out);
  ASSERT_EQ(s.flown_plan().actions.size(), 3u);
  // Act: ... when revision 2 comes, planned from the go-to: fly to (40, 10, 12).
  DronePlan next = plan_with({nav(0, ActionKind::GoTo, {40, 10, 12}), nav(1, ActionKind::Land, Vec3::Zero())});
  next.revision = 2;
  next.stamp = 8.5;
  out = {};
  s.on_plan(next, 9.5, out);
  // Assert: it lands, takes off again straight up to 12 m where it landed, then flies the new go-to.
  const DronePlan flown = s.flown_plan();
  ASSERT_EQ(flown.actions.size(), 6u);
  EXPECT_EQ(flown.actions[2].kind, ActionKind::Land);
  EXPECT_EQ(flown.actions[3].id, "take-off-again");
  EXPECT_EQ(flown.actions[3].kind, ActionKind::TakeOff);
  ASSERT_EQ(flown.actions[3].navigation.waypoints.size(), 1u);
  EXPECT_EQ(flown.actions[3].navigation.waypoints[0], Vec3(20, 0, 12));
  EXPECT_EQ(flown.actions[4].kind, ActionKind::GoTo);
  EXPECT_EQ(flown.actions[4].index, 4u);
}

}  // namespace
}  // namespace cf::scheduler
