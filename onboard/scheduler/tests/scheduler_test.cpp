#include "cf/scheduler/scheduler.hpp"

#include <gtest/gtest.h>

#include "scheduler_fixtures.hpp"

namespace cf::scheduler {
namespace {
using namespace fixtures;  // NOLINT(google-build-using-namespace): this file's own fixtures

TEST(Scheduler, WaitsForAHealthyVehicleBeforeMoving) {
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), nav(1, ActionKind::Land, Vec3::Zero())}), 0.0, out);
  EXPECT_TRUE(out.orders.empty());
  VehicleState low = healthy();
  low.battery = 0.1;
  s.on_vehicle_state(low, 0.5);
  s.tick(0.5, out);
  EXPECT_TRUE(out.orders.empty());
  EXPECT_NE(s.reason().find("battery below"), std::string::npos);
  s.on_vehicle_state(healthy(), 0.6);
  s.tick(0.6, out);
  ASSERT_EQ(out.orders.size(), 1u);
  EXPECT_EQ(out.orders[0].kind, ExecutorOrderKind::Navigate);
  EXPECT_EQ(out.orders[0].action.kind, ActionKind::TakeOff);
}

TEST(Scheduler, OnTheGroundWithoutAGpsFixTheTakeOffIsOrderedForTheAutopilotToJudge) {
  // Arrange: landed, no fix (the autopilot's arming checks and the vehicle layer's readiness wait say
  // why it cannot fly; a plan held here would never be re-planned).
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  VehicleState no_fix = healthy();
  no_fix.gps_fix = GpsFix::NoFix;
  s.on_vehicle_state(no_fix, 0.0);
  // Act
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), nav(1, ActionKind::Land, Vec3::Zero())}), 0.0, out);
  // Assert
  ASSERT_EQ(out.orders.size(), 1u);
  EXPECT_EQ(out.orders[0].action.kind, ActionKind::TakeOff);
}

TEST(Scheduler, EmptyPlanCompletesWithoutMoving) {
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({}), 0.0, out);
  EXPECT_TRUE(out.orders.empty());
  EXPECT_EQ(s.state(), SchedulerState::Completed);
}

TEST(Scheduler, InvalidPlanIsRejectedAndNeverMoves) {
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  auto bad = shot(1, "s", "GO", 0);
  bad.shot.duration = -1;
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), bad}), 0.0, out);
  s.tick(0.1, out);
  EXPECT_TRUE(out.orders.empty());
  EXPECT_EQ(s.state(), SchedulerState::Rejected);
  EXPECT_NE(s.reason().find("action 1 (s): shot duration must be > 0"), std::string::npos);
}

TEST(Scheduler, PlanThatDoesNotTakeOffFromTheGroundIsRejected) {
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::GoTo, {5, 0, 10})}), 0.0, out);
  EXPECT_TRUE(out.orders.empty());
  EXPECT_EQ(s.state(), SchedulerState::Rejected);
}

TEST(Scheduler, ShotWaitsAtItsStartPoseAndStartsAtEventTimePlusDelay) {
  // Arrange: take-off, then a shot on GO with a 2 s delay.
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), shot(1, "s", "GO", 2.0),
                       nav(2, ActionKind::Land, Vec3::Zero())}),
            0.0, out);
  const ExecutorOrder takeoff = out.orders.back();
  out = {};
  s.on_executor_report(done(takeoff, 0.0, 6.0), 6.0, out);
  ASSERT_EQ(out.orders.size(), 1u);
  EXPECT_EQ(out.orders[0].kind, ExecutorOrderKind::PrepareShot);
  EXPECT_EQ(s.progress()[1].state, ActionState::WaitingEvent);
  // Act: the event happened at t = 20.00 and reached this drone 0.3 s later.
  out = {};
  s.on_event(event("GO", 20.0), 20.3, out);
  // Assert: the shot is ordered to start at 22.0, not 22.3; no lateness.
  ASSERT_EQ(out.orders.size(), 1u);
  EXPECT_EQ(out.orders[0].kind, ExecutorOrderKind::StartShot);
  EXPECT_DOUBLE_EQ(out.orders[0].start_time, 22.0);
  EXPECT_DOUBLE_EQ(s.progress()[1].scheduled_start, 22.0);
  EXPECT_DOUBLE_EQ(s.progress()[1].lateness, 0.0);
}

TEST(Scheduler, AShotReadyAfterItsEventStartsAtOnceAndSaysTheDroneWasLate) {
  // Arrange
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), shot(1, "s", "GO", 0.0)}), 0.0, out);
  const ExecutorOrder takeoff = out.orders.back();
  out = {};
  // Act: GO comes at once, while the drone still takes off, which ends at 7.5 s.
  s.on_event(event("GO", 3.0), 3.0, out);
  s.on_executor_report(done(takeoff, 0.0, 7.5), 7.5, out);
  // Assert: started at 7.5 s, 4.5 s late, the drone's lateness (the event was on time).
  ASSERT_EQ(out.orders.back().kind, ExecutorOrderKind::StartShot);
  EXPECT_DOUBLE_EQ(out.orders.back().start_time, 7.5);
  EXPECT_DOUBLE_EQ(s.progress()[1].lateness, 4.5);
  EXPECT_EQ(s.progress()[1].reason, "ready late: started 4.500000 s after event time + delay");
}

TEST(Scheduler, AnEventThatComesAfterItsTimeStartsTheWaitingShotAtOnceAndSaysTheEventWasLate) {
  // Arrange: the shot waits at its start from 6 s.
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), shot(1, "s", "GO", 1.0)}), 0.0, out);
  s.on_executor_report(done(out.orders.back(), 0.0, 6.0), 6.0, out);
  out = {};
  // Act: GO happened at 20 s and arrives at 24 s.
  s.on_event(event("GO", 20.0), 24.0, out);
  // Assert: started at once, 3 s after 20 s + the 1 s delay.
  ASSERT_EQ(out.orders.back().kind, ExecutorOrderKind::StartShot);
  EXPECT_DOUBLE_EQ(out.orders.back().start_time, 24.0);
  EXPECT_DOUBLE_EQ(s.progress()[1].lateness, 3.0);
  EXPECT_EQ(s.progress()[1].reason, "event arrived late: started 3.000000 s after event time + delay");
}

TEST(Scheduler, AChainedShotReachedEarlyIsHeldToItsPlannedStartMovedByHowLateItsEventCame) {
  // Arrange: GO was expected to start "race" at 20 s; "after" (4 s of run-up) is planned at 50 s,
  // behind a go-to planned from 35 to 46 s. GO comes 2 s late.
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  auto race = shot(1, "race", "GO", 0.0);
  race.planned_start = 20.0;
  auto go_to = nav(2, ActionKind::GoTo, {30, 0, 10});
  go_to.planned_start = 35.0;
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), race, go_to, chained(3, "after", 50.0, 4.0)}), 0.0,
            out);
  s.on_executor_report(done(out.orders.back(), 0.0, 6.0), 6.0, out);
  s.on_event(event("GO", 22.0), 22.0, out);
  s.on_executor_report(done(out.orders.back(), 22.0, 37.0), 37.0, out);
  // Act: the go-to ends at 41 s, 7 s before the plan's 46 s moved by 2 s.
  s.on_executor_report(done(out.orders.back(), 37.0, 41.0), 41.0, out);
  // Assert: "after" starts at 52 s (its run-up from 48 s), not at 45 s.
  ASSERT_EQ(out.orders.back().kind, ExecutorOrderKind::StartShot);
  EXPECT_EQ(out.orders.back().action.id, "after");
  EXPECT_DOUBLE_EQ(out.orders.back().start_time, 52.0);
}

TEST(Scheduler, AChainedShotReachedLateStartsOnceItsRunUpIsFlown) {
  // Arrange: "after" planned at 20 s with 3 s of run-up, behind a go-to that ends at 25 s.
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), nav(1, ActionKind::GoTo, {30, 0, 10}),
                       chained(2, "after", 20.0, 3.0)}),
            0.0, out);
  s.on_executor_report(done(out.orders.back(), 0.0, 6.0), 6.0, out);
  // Act
  s.on_executor_report(done(out.orders.back(), 6.0, 25.0), 25.0, out);
  // Assert: 28 s, the run-up's 3 s after the drone got there.
  ASSERT_EQ(out.orders.back().kind, ExecutorOrderKind::StartShot);
  EXPECT_DOUBLE_EQ(out.orders.back().start_time, 28.0);
}

TEST(Scheduler, DuplicateEventTriggersOnce) {
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), shot(1, "a", "GO", 0), shot(2, "b", "GO", 0)}), 0.0,
            out);
  const ExecutorOrder takeoff = out.orders.back();
  s.on_executor_report(done(takeoff, 0, 5), 5.0, out);
  out = {};
  s.on_event(event("GO", 10.0), 10.0, out);
  const ExecutorOrder a = out.orders.back();
  out = {};
  s.on_executor_report(done(a, 10, 20), 20.0, out);  // shot b waits for GO, which already happened
  s.on_event(event("GO", 30.0), 30.0, out);          // a duplicate with another time
  ASSERT_EQ(out.orders.size(), 1u);
  EXPECT_DOUBLE_EQ(out.orders[0].start_time, 20.0);
  EXPECT_DOUBLE_EQ(s.progress()[2].lateness, 10.0);
}

TEST(Scheduler, StaleExecutorReportsAreIgnoredAndTheLastDoneCompletes) {
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), nav(1, ActionKind::Land, Vec3::Zero())}), 0.0, out);
  ExecutorOrder takeoff = out.orders.back();
  ExecutorOrder stale = takeoff;
  stale.seq = 999;
  s.on_executor_report(done(stale, 0, 1), 1.0, out);
  EXPECT_EQ(s.current_action(), 0);
  s.on_executor_report(done(takeoff, 0, 5), 5.0, out);
  const ExecutorOrder land = out.orders.back();
  s.on_executor_report(done(land, 5, 15), 15.0, out);
  EXPECT_EQ(s.state(), SchedulerState::Completed);
  EXPECT_EQ(s.progress()[1].state, ActionState::Done);
}

TEST(Scheduler, FailedNavigationLandsInPlace) {
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 10}), nav(1, ActionKind::GoTo, {50, 0, 10}),
                       nav(2, ActionKind::Land, Vec3::Zero())}),
            0.0, out);
  s.on_executor_report(done(out.orders.back(), 0, 5), 5.0, out);
  s.on_vehicle_state(healthy(FlightState::FlyingAuto), 5.0);
  const ExecutorOrder go = out.orders.back();
  out = {};
  s.on_executor_report(report(go, ActionState::Failed, 5, 40, "go-to did not arrive in time"), 40.0, out);
  EXPECT_EQ(s.state(), SchedulerState::Emergency);
  ASSERT_EQ(out.orders.size(), 1u);
  EXPECT_EQ(out.orders[0].action.kind, ActionKind::Land);
  EXPECT_EQ(s.progress()[2].state, ActionState::Cancelled);
}

}  // namespace
}  // namespace cf::scheduler
