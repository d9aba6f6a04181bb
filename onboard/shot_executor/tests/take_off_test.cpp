// The take-off behaviour against a vehicle that will not go: asked again once a second, given up after
// `takeoff_refusals` refusals with the vehicle's reason (the scheduler then re-plans around the drone).
#include <gtest/gtest.h>

#include "cf/shot_executor/behaviours.hpp"

namespace cf::executor {
namespace {

struct LandedDrone {
  VehicleState vehicle;
  Mat3 camera = Mat3::Identity();
  TargetTracks none;
  std::optional<VehicleRefusal> refusal;
  LandedDrone() { vehicle.flight_state = FlightState::LandedDisarmed; }
  [[nodiscard]] Inputs inputs() const {
    return Inputs{vehicle, camera, none, false, false, nullptr, nullptr, refusal ? &*refusal : nullptr};
  }
};

PlannedAction take_off_to(double z) {
  PlannedAction a;
  a.kind = ActionKind::TakeOff;
  a.navigation.waypoints = {{0, 0, z}};
  return a;
}

TEST(TakeOffBehaviour, FailsWithTheVehiclesReasonAfterTheRefusalsAllowed) {
  // Arrange: 3 refusals allowed; steps of 30 ms; the autopilot refuses each request, 90 ms after it.
  LandedDrone d;
  ExecutorSettings s;
  s.takeoff_refusals = 3;
  TakeOffBehaviour take_off(take_off_to(15), s);
  ExecutorOutputs out;
  take_off.activate(d.inputs(), 0.0, out);
  ASSERT_TRUE(out.vehicle);
  EXPECT_EQ(out.vehicle->kind, VehicleRequest::Kind::TakeOff);
  EXPECT_DOUBLE_EQ(out.vehicle->target.z(), 15.0);
  std::vector<BehaviourResult> results;
  std::vector<double> asked_again;
  const std::string why = "the autopilot refused ARM: MAV_RESULT_DENIED (2) (it said \"PreArm: Compass not healthy\")";
  // Act
  for (int k = 1; k < 150; ++k) {
    const double t = 0.03 * k;
    if (k == 3 || k == 37 || k == 71) d.refusal = VehicleRefusal{why, t};
    ExecutorOutputs step;
    results.push_back(take_off.run(d.inputs(), t, 0.03, step));
    if (step.vehicle) asked_again.push_back(t);
    if (results.back().progress != Progress::Running) break;
  }
  // Assert: asked again once a second (at 1.02 and 2.04 s) while refused, failed at the third refusal
  // (2.13 s) with its reason.
  ASSERT_EQ(asked_again.size(), 2u);
  EXPECT_NEAR(asked_again[0], 1.02, 1e-9);
  EXPECT_NEAR(asked_again[1], 2.04, 1e-9);
  EXPECT_EQ(results.back().progress, Progress::Failed);
  EXPECT_EQ(results.back().reason, "take-off refused 3 times: " + why);
  EXPECT_EQ(results.size(), 71u);
}

TEST(TakeOffBehaviour, ARefusalBeforeItStartedOrSeenTwiceCountsOnce) {
  // Arrange: a refusal left from an earlier take-off, then one new one, seen at every step.
  LandedDrone d;
  ExecutorSettings s;
  s.takeoff_refusals = 2;
  d.refusal = VehicleRefusal{"an old one", 3.0};
  TakeOffBehaviour take_off(take_off_to(15), s);
  ExecutorOutputs out;
  take_off.activate(d.inputs(), 5.0, out);
  // Act
  BehaviourResult last;
  for (int k = 1; k < 100; ++k) {
    const double t = 5.0 + 0.03 * k;
    if (k == 10) d.refusal = VehicleRefusal{"take-off refused in flight state landed-armed", t};
    ExecutorOutputs step;
    last = take_off.run(d.inputs(), t, 0.03, step);
    if (last.progress != Progress::Running) break;
  }
  // Assert: one refusal counted: still trying.
  EXPECT_EQ(last.progress, Progress::Running) << last.reason;
}

// Steps a take-off at 10 Hz until `until` s or its end; the vehicle arms at `arms_at` (never: negative) and
// is at its altitude 5 s later.
BehaviourResult fly_take_off(double arms_at, double until, double arming_timeout) {
  LandedDrone d;
  ExecutorSettings s;
  s.takeoff_arming_timeout = arming_timeout;
  TakeOffBehaviour take_off(take_off_to(10), s);
  ExecutorOutputs out;
  take_off.activate(d.inputs(), 0.0, out);
  BehaviourResult last;
  for (int k = 1; 0.1 * k <= until; ++k) {
    const double t = 0.1 * k;
    if (arms_at >= 0 && t >= arms_at) d.vehicle.flight_state = FlightState::TakingOff;
    if (arms_at >= 0 && t >= arms_at + 5.0) {
      d.vehicle.flight_state = FlightState::FlyingAuto;
      d.vehicle.position.z() = 10.0;
    }
    ExecutorOutputs step;
    last = take_off.run(d.inputs(), t, 0.1, step);
    if (last.progress != Progress::Running) break;
  }
  return last;
}

TEST(TakeOffBehaviour, WaitsForAVehicleThatArmsLateAndTimesItsClimbFromThen) {
  // A vehicle whose autopilot gets its position 80 s on (navigation_timeout_margin 30 s + 10 m would have
  // given up at 40 s): the take-off waits, and is done when it is up.
  const BehaviourResult late = fly_take_off(80.0, 200.0, 150.0);
  EXPECT_EQ(late.progress, Progress::Done) << late.reason;
  // One that never arms fails once the wait is over, saying so.
  const BehaviourResult never = fly_take_off(-1.0, 200.0, 150.0);
  EXPECT_EQ(never.progress, Progress::Failed);
  EXPECT_EQ(never.reason, "the vehicle did not arm within 150.00 s");
}

}  // namespace
}  // namespace cf::executor
