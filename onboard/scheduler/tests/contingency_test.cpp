// Contingencies in flight: what the scheduler orders, reports and raises when the battery, the GPS, the
// ground link or the executor fails, or the ground raises an alarm.
#include <gtest/gtest.h>

#include "cf/scheduler/landing_site.hpp"
#include "cf/scheduler/scheduler.hpp"
#include "scheduler_fixtures.hpp"

namespace cf::scheduler {
namespace {
using namespace fixtures;  // NOLINT(google-build-using-namespace): this file's own fixtures

// Home 60 m west of the drone's shot, a field 50 m east behind a wall: 1000 s of endurance at 5 m/s.
SafetyMap field_behind_a_wall() {
  SafetyMap m;
  m.landing_sites = {{-60, 0, 0}, {50, 0, 0}};
  m.no_fly_zones = {{"wall", {{20, -100, 0}, {25, -100, 0}, {25, 100, 0}, {20, 100, 0}}, 0.0, 120.0}};
  m.endurance = 1000.0;
  m.cruise_speed = 5.0;
  m.margin = 3.0;
  return m;
}

VehicleState flying_at(const Vec3& p, double battery = 0.8) {
  VehicleState s = healthy(FlightState::FlyingAuto);
  s.position = p;
  s.battery = battery;
  return s;
}

// A drone 15 m up at the origin, in shot "a" (started by GO), with "b" and the way home still to come.
struct InShot {
  explicit InShot(SchedulerSettings settings = {}) : s("d1", settings) {
    DronePlan plan = plan_with({nav(0, ActionKind::TakeOff, {0, 0, 15}), shot(1, "a", "GO", 0), shot(2, "b", "", 0),
                                nav(3, ActionKind::GoTo, {-60, 0, 15}), nav(4, ActionKind::Land, Vec3::Zero())});
    plan.safety = field_behind_a_wall();
    s.on_vehicle_state(healthy(), 0.0);
    s.on_plan(plan, 0.0, out);
    s.on_vehicle_state(flying_at({0, 0, 15}), 5.0);
    s.on_executor_report(done(out.orders.back(), 0, 5), 5.0, out);
    s.on_event(event("GO", 5.0), 5.0, out);
    shot_order = out.orders.back();
    out = {};
  }
  Scheduler s;
  SchedulerOutputs out;
  ExecutorOrder shot_order;
};

TEST(Contingency, LowBatteryMidShotFliesTheSafeWayToTheClosestSiteAndLands) {
  // Arrange: 12 % left: 120 s of flight, less 15 s of descent, at 5 m/s: 525 m of range.
  InShot f;
  f.s.on_ground_contact(9.9);
  f.s.on_vehicle_state(flying_at({0, 0, 15}, 0.12), 10.0);
  // Act
  f.s.tick(10.0, f.out);
  // Assert: the shot is interrupted, the rest cancelled, and the drone flies home (60 m: the field is
  // 50 m away but only round the wall), at its height, then lands.
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  EXPECT_EQ(f.s.progress()[1].state, ActionState::Failed);
  EXPECT_EQ(f.s.progress()[1].reason, "interrupted: low battery: 12 % left, threshold 15 %");
  for (std::size_t k = 2; k <= 4; ++k) EXPECT_EQ(f.s.progress()[k].state, ActionState::Cancelled) << k;
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].kind, AlarmKind::LowBattery);
  EXPECT_EQ(f.out.alarms[0].source, "d1");
  EXPECT_EQ(f.out.alarms[0].message,
            "low battery: 12 % left, threshold 15 %: flying 60 m to its home (-60, 0), then landing");
  ASSERT_EQ(f.out.orders.size(), 1u);
  const ExecutorOrder go = f.out.orders[0];
  EXPECT_EQ(go.kind, ExecutorOrderKind::Navigate);
  EXPECT_EQ(go.action.id, "emergency-go-to");
  ASSERT_EQ(go.action.navigation.waypoints.size(), 1u);
  EXPECT_NEAR((go.action.navigation.waypoints[0] - Vec3(-60, 0, 15)).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(go.action.navigation.speed, 5.0);
  // ... and once there, lands; the scheduler stays in emergency after the landing.
  f.out = {};
  f.s.on_executor_report(done(go, 10, 25), 25.0, f.out);
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].action.kind, ActionKind::Land);
  f.s.on_executor_report(done(f.out.orders[0], 25, 40), 40.0, f.out);
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  EXPECT_EQ(f.s.current_action(), -1);
}

TEST(Contingency, TheAutopilotCallingItsBatteryLowAboveTheThresholdIsALowBatteryContingency) {
  // Arrange: 40 % left, above the 15 % here, but the autopilot's failsafe (it knows the pack) says low.
  InShot f;
  f.s.on_ground_contact(9.9);
  VehicleState st = flying_at({0, 0, 15}, 0.40);
  st.battery_low = true;
  f.s.on_vehicle_state(st, 10.0);
  // Act
  f.s.tick(10.0, f.out);
  // Assert: the same contingency as a charge under the threshold, in the autopilot's name.
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  EXPECT_EQ(f.s.progress()[1].reason,
            "interrupted: low battery: the autopilot says so with 40 % left (threshold here 15 %)");
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].kind, AlarmKind::LowBattery);
  EXPECT_EQ(
      f.out.alarms[0].message,
      "low battery: the autopilot says so with 40 % left (threshold here 15 %): flying 60 m to its home (-60, 0), "
      "then landing");
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].action.id, "emergency-go-to");
}

TEST(Contingency, BeyondReachOfEverySiteItLandsWhereItIsAndSaysWhy) {
  // 2 % left: 20 s less 15 s of descent, 25 m of range; home is 60 m away.
  InShot f;
  f.s.on_ground_contact(9.9);
  f.s.on_vehicle_state(flying_at({0, 0, 15}, 0.02), 10.0);
  f.s.tick(10.0, f.out);
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].message,
            "low battery: 2 % left, threshold 15 %: landing where it is: no landing site within 25 m of flight: "
            "the nearest is 60 m away");
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].action.id, "emergency-land");
}

TEST(Contingency, GpsLossLandsInPlaceAfterTheTimeout) {
  InShot f;
  VehicleState lost = flying_at({0, 0, 15});
  lost.gps_fix = GpsFix::NoFix;
  lost.satellites = 2;
  f.s.on_ground_contact(10.0);
  f.s.on_vehicle_state(flying_at({0, 0, 15}), 10.0);  // the last state with a fix
  f.s.on_vehicle_state(lost, 10.02);
  f.s.tick(10.5, f.out);
  EXPECT_TRUE(f.out.orders.empty());  // within the 1 s timeout: a glitch, not a loss
  f.s.on_vehicle_state(lost, 11.1);
  f.s.tick(11.1, f.out);
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].action.id, "emergency-land");
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].kind, AlarmKind::GpsLoss);
  EXPECT_EQ(f.out.alarms[0].message,
            "GPS lost: no 3-D fix for 1.1 s (2 satellites): landing where it is (no position to navigate by)");
}

TEST(Contingency, GpsLostOnTheWayToASiteLandsWhereItIs) {
  InShot f;
  f.s.on_ground_contact(10.0);
  f.s.on_vehicle_state(flying_at({0, 0, 15}, 0.12), 10.0);
  f.s.tick(10.0, f.out);
  ASSERT_EQ(f.out.orders.back().action.id, "emergency-go-to");
  f.out = {};
  VehicleState lost = flying_at({-20, 0, 15}, 0.11);
  lost.gps_fix = GpsFix::Fix2D;
  f.s.on_vehicle_state(lost, 14.0);
  f.s.on_vehicle_state(lost, 15.5);
  f.s.tick(15.5, f.out);
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].action.id, "emergency-land");
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].kind, AlarmKind::GpsLoss);
  f.out = {};
  f.s.tick(16.0, f.out);  // once is enough
  EXPECT_TRUE(f.out.orders.empty());
  EXPECT_TRUE(f.out.alarms.empty());
}

TEST(Contingency, LinkLossUnderContinueFliesOnThenLandsAfterTheLimit) {
  SchedulerSettings settings;
  settings.contingency.link_timeout = 3.0;
  settings.contingency.link_land_after = 20.0;
  InShot f(settings);
  f.s.on_ground_contact(6.0);
  f.s.tick(8.9, f.out);
  EXPECT_TRUE(f.out.alarms.empty());
  f.s.tick(9.1, f.out);  // 3.1 s of silence
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].message,
            "ground link lost at t=6.0000 s: the plan goes on (landing if it is not back within 20 s)");
  EXPECT_TRUE(f.out.orders.empty());
  EXPECT_EQ(f.s.state(), SchedulerState::Running);
  f.out = {};
  f.s.on_vehicle_state(flying_at({0, 0, 15}), 26.1);
  f.s.tick(26.1, f.out);  // 20.1 s
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].kind, AlarmKind::LinkLoss);
  EXPECT_EQ(f.out.orders.back().action.id, "emergency-go-to");
}

TEST(Contingency, LinkLossUnderHoldHoversAndResumesWithTheNextActionWhenItIsBack) {
  SchedulerSettings settings;
  settings.contingency.link_policy = LinkLossPolicy::Hold;
  InShot f(settings);
  f.s.on_ground_contact(6.0);
  f.s.tick(9.5, f.out);
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].kind, ExecutorOrderKind::Stop);
  EXPECT_EQ(f.s.progress()[1].state, ActionState::Failed);
  EXPECT_EQ(f.s.progress()[1].reason, "interrupted: ground link lost at t=6.0000 s, holding");
  EXPECT_EQ(f.s.reason(), "holding: ground link lost at t=6.0000 s");
  f.out = {};
  f.s.on_ground_contact(12.0);
  f.s.tick(12.0, f.out);
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].message, "ground link back after 6 s");
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].action.id, "b");
  EXPECT_EQ(f.s.state(), SchedulerState::Running);
}

TEST(Contingency, LinkLossUnderLandLandsAtOnce) {
  SchedulerSettings settings;
  settings.contingency.link_policy = LinkLossPolicy::Land;
  InShot f(settings);
  f.s.on_ground_contact(6.0);
  f.s.tick(9.5, f.out);
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].message,
            "ground link lost: no mission status for 3.5 s (policy land): flying 60 m to its home (-60, 0), then "
            "landing");
}

TEST(Contingency, NonFiniteCommandFromTheExecutorIsAnEmergencyNotAFailedShot) {
  InShot f;
  ExecutorReport nan = report(f.shot_order, ActionState::Failed, 5, 7, "non-finite command from shot a: stopped");
  nan.non_finite = true;
  f.s.on_executor_report(nan, 7.0, f.out);
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  EXPECT_EQ(f.s.progress()[2].state, ActionState::Cancelled);  // shot b is not tried
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].kind, AlarmKind::NonFinite);
  EXPECT_EQ(f.out.orders.back().action.id, "emergency-go-to");
}

TEST(Contingency, AnAlarmFromTheGroundLandsTheDroneItNames) {
  InShot f;
  f.s.on_alarm({"d2", AlarmKind::LowBattery, "", "d2 is low", 7.0}, 7.0, f.out);  // another drone's own
  f.s.on_alarm({kGroundSource, AlarmKind::Operator, "d3", "land d3", 7.0}, 7.0, f.out);
  EXPECT_EQ(f.s.state(), SchedulerState::Running);
  f.s.on_alarm({kGroundSource, AlarmKind::Operator, "d1", "director's abort", 8.0}, 8.0, f.out);
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  EXPECT_EQ(f.s.progress()[1].reason, "interrupted: alarm from the ground: director's abort");
  EXPECT_EQ(f.out.orders.back().action.id, "emergency-go-to");
}

TEST(Contingency, APlanThatArrivesDuringTheEmergencyIsNotFlown) {
  InShot f;
  f.s.on_alarm({kGroundSource, AlarmKind::Operator, "", "abort", 8.0}, 8.0, f.out);
  f.out = {};
  DronePlan replan = plan_with({nav(0, ActionKind::GoTo, {10, 0, 15})});
  replan.revision = 2;
  f.s.on_plan(replan, 9.0, f.out);
  EXPECT_TRUE(f.out.orders.empty());
  EXPECT_EQ(f.s.revision(), 1u);
}

TEST(Contingency, AutopilotLostInFlightIsLeftToItsFailsafeAndLandedOnceTheLayerHasItBack) {
  // Arrange: mid-shot, the vehicle layer loses the autopilot (its link): its state says emergency.
  InShot f;
  VehicleState lost = flying_at({0, 0, 15});
  lost.flight_state = FlightState::Emergency;
  f.s.on_ground_contact(9.9);
  f.s.on_vehicle_state(lost, 10.0);
  // Act
  f.s.tick(10.0, f.out);
  // Assert: the shot is stopped and the plan given up; nothing is flown while the autopilot is on its own.
  EXPECT_EQ(f.s.state(), SchedulerState::Emergency);
  EXPECT_EQ(f.s.progress()[1].state, ActionState::Failed);
  EXPECT_EQ(f.s.progress()[1].reason, "interrupted: the vehicle layer lost the autopilot in flight");
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].kind, AlarmKind::Autopilot);
  EXPECT_EQ(f.out.alarms[0].message,
            "the vehicle layer lost the autopilot in flight: the autopilot's own failsafe has it; the emergency "
            "landing once the layer has it back");
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].kind, ExecutorOrderKind::Stop);
  EXPECT_EQ(f.out.orders[0].action.id, "a");
  f.out = {};
  f.s.on_vehicle_state(lost, 11.0);
  f.s.tick(11.0, f.out);
  EXPECT_TRUE(f.out.orders.empty());
  EXPECT_TRUE(f.out.alarms.empty());
  // Act: back, hovering 2 m on where its failsafe stopped it.
  f.s.on_vehicle_state(flying_at({2, 0, 15}), 12.0);
  f.s.tick(12.0, f.out);
  // Assert: the emergency landing as for any contingency in flight: home, 62 m west (the field is behind
  // the wall), at its height.
  ASSERT_EQ(f.out.alarms.size(), 1u);
  EXPECT_EQ(f.out.alarms[0].kind, AlarmKind::Autopilot);
  EXPECT_EQ(f.out.alarms[0].message.rfind("the vehicle layer has the autopilot back: flying 62 m to its home", 0), 0u)
      << f.out.alarms[0].message;
  ASSERT_EQ(f.out.orders.size(), 1u);
  EXPECT_EQ(f.out.orders[0].action.id, "emergency-go-to");
  ASSERT_EQ(f.out.orders[0].action.navigation.waypoints.size(), 1u);
  EXPECT_NEAR((f.out.orders[0].action.navigation.waypoints[0] - Vec3(-60, 0, 15)).norm(), 0.0, 1e-9);
}

TEST(Contingency, AutopilotLostOnTheGroundRaisesNothing) {
  // Arrange: landed, before take-off, the layer loses the autopilot.
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 15})}), 0.0, out);
  VehicleState lost = healthy();
  lost.flight_state = FlightState::Emergency;
  out = {};
  // Act
  s.on_vehicle_state(lost, 1.0);
  s.tick(1.0, out);
  // Assert: it never flew: nothing for its failsafe to do, it waits for a healthy vehicle.
  EXPECT_TRUE(out.alarms.empty());
  EXPECT_NE(s.state(), SchedulerState::Emergency);
}

TEST(Contingency, ATakeOffThatFailsOnTheGroundGivesUpThePlanAndStaysThere) {
  // Arrange: the take-off ordered; the autopilot refuses to arm (the executor gives up, with why).
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_vehicle_state(healthy(), 0.0);
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 15}), shot(1, "a", "GO", 0)}), 0.0, out);
  ASSERT_FALSE(out.orders.empty());
  const ExecutorOrder take_off = out.orders.back();
  out = {};
  // Act
  s.on_executor_report(report(take_off, ActionState::Failed, 0.0, 2.2, "take-off refused 3 times: ARM denied"), 2.2,
                       out);
  // Assert: an emergency that lands nothing: it is on the ground; the ground re-plans its shot.
  EXPECT_EQ(s.state(), SchedulerState::Emergency);
  ASSERT_EQ(out.alarms.size(), 1u);
  EXPECT_EQ(out.alarms[0].message,
            "take-off-0 failed (take-off refused 3 times: ARM denied): on the ground, staying there");
  EXPECT_TRUE(out.orders.empty());
  EXPECT_EQ(s.progress()[1].state, ActionState::Cancelled);
}

TEST(Contingency, OnTheGroundNothingIsRaised) {
  // Arrange: a plan, a landed drone with a low battery and no GPS, and no word from the ground for long.
  Scheduler s("d1", SchedulerSettings{});
  SchedulerOutputs out;
  s.on_plan(plan_with({nav(0, ActionKind::TakeOff, {0, 0, 15})}), 0.0, out);
  VehicleState landed = healthy();
  landed.battery = 0.05;
  landed.gps_fix = GpsFix::NoFix;
  s.on_vehicle_state(landed, 0.0);
  // Act
  s.on_vehicle_state(landed, 30.0);
  s.tick(30.0, out);
  // Assert: it waits (too low to start), it does not "land".
  EXPECT_TRUE(out.alarms.empty());
  EXPECT_TRUE(out.orders.empty());
  EXPECT_EQ(s.state(), SchedulerState::Running);
}

TEST(LandingSite, RangeIsWhatIsLeftAfterTheDescent) {
  SafetyMap m = field_behind_a_wall();
  EXPECT_DOUBLE_EQ(remaining_range(m, 0.12, 15.0), (120.0 - 15.0) * 5.0);
  EXPECT_DOUBLE_EQ(remaining_range(m, 0.01, 15.0), 0.0);
}

}  // namespace
}  // namespace cf::scheduler
