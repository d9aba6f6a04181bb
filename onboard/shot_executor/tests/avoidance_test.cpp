#include <gtest/gtest.h>

#include "cf/shot_executor/shot_executor.hpp"

namespace cf::executor {
namespace {

struct Bench {
  VehicleState vehicle;
  Mat3 camera = Mat3::Identity();
  TargetTracks none;
  AvoidanceCommand avoid{Vec3(1, -2, 0), "bravo"};
  Bench() {
    vehicle.position = Vec3(0, 0, 10);
    vehicle.flight_state = FlightState::FlyingAuto;
  }
  [[nodiscard]] Inputs inputs(bool avoiding) const {
    return Inputs{vehicle, camera, none, false, false, nullptr, avoiding ? &avoid : nullptr};
  }
};

PlannedAction go_to(std::vector<Vec3> waypoints) {
  PlannedAction a;
  a.kind = ActionKind::GoTo;
  a.navigation.waypoints = std::move(waypoints);
  a.navigation.speed = 4.0;
  return a;
}

TEST(ExecutorAvoidance, AGoToGivesWayThenSendsItsWaypointAgain) {
  // Arrange: a go-to 40 m east at 4 m/s.
  Bench b;
  ShotExecutor exec(ExecutorSettings{});
  ExecutorOutputs out;
  exec.on_order({1, ExecutorOrderKind::Navigate, go_to({{40, 0, 10}}), 0}, b.inputs(false), 0.0, out);

  // Act: one step without a conflict, one with, one after.
  ExecutorOutputs before, during, after;
  exec.step(b.inputs(false), 0.02, before);
  exec.step(b.inputs(true), 0.04, during);
  exec.step(b.inputs(false), 0.06, after);

  // Assert: the go-to's wanted velocity is straight at the waypoint at its speed, whoever flies.
  ASSERT_TRUE(before.preferred_velocity);
  EXPECT_TRUE(before.preferred_velocity->isApprox(Vec3(4, 0, 0)));
  EXPECT_FALSE(before.velocity);
  ASSERT_TRUE(during.velocity);
  EXPECT_TRUE(during.velocity->velocity.isApprox(Vec3(1, -2, 0)));
  EXPECT_TRUE(during.preferred_velocity->isApprox(Vec3(4, 0, 0)));
  ASSERT_EQ(during.notes.size(), 1u);
  EXPECT_EQ(during.notes[0], "avoiding bravo: the avoidance velocity comes first");
  EXPECT_TRUE(exec.busy());
  ASSERT_TRUE(after.vehicle);
  EXPECT_EQ(after.vehicle->kind, VehicleRequest::Kind::GoTo);
  EXPECT_EQ(after.vehicle->target, Vec3(40, 0, 10));
  EXPECT_FALSE(after.velocity);
  EXPECT_FALSE(exec.avoiding());
}

TEST(ExecutorAvoidance, AWaypointReachedWhileAvoidingIsNotSentUntilItEnds) {
  Bench b;
  ShotExecutor exec(ExecutorSettings{});
  ExecutorOutputs out;
  exec.on_order({1, ExecutorOrderKind::Navigate, go_to({{10, 0, 10}, {20, 2, 10}}), 0}, b.inputs(false), 0.0, out);
  b.vehicle.position = Vec3(9, 0, 10);  // within the corner radius of the first, gentle, corner
  b.vehicle.velocity = Vec3(4, 0, 0);
  ExecutorOutputs during, after;
  exec.step(b.inputs(true), 0.02, during);
  exec.step(b.inputs(false), 0.04, after);
  EXPECT_FALSE(during.vehicle);
  ASSERT_TRUE(after.vehicle);
  EXPECT_EQ(after.vehicle->target, Vec3(20, 2, 10));
}

TEST(ExecutorAvoidance, AnIdleDroneGivesWayAndHoldsWhereItEndsUp) {
  Bench b;
  ShotExecutor exec(ExecutorSettings{});
  ExecutorOutputs idle, during, after;
  exec.step(b.inputs(false), 0.0, idle);
  exec.step(b.inputs(true), 0.02, during);
  exec.step(b.inputs(false), 0.04, after);
  EXPECT_TRUE(idle.preferred_velocity->isZero());
  EXPECT_FALSE(idle.velocity);
  ASSERT_TRUE(during.velocity);
  EXPECT_TRUE(during.velocity->velocity.isApprox(Vec3(1, -2, 0)));
  ASSERT_TRUE(after.vehicle);
  EXPECT_EQ(after.vehicle->kind, VehicleRequest::Kind::Hold);
}

TEST(ExecutorAvoidance, TakeOffAndLandingAreNotTakenOver) {
  Bench b;
  b.vehicle.flight_state = FlightState::TakingOff;
  ShotExecutor exec(ExecutorSettings{});
  PlannedAction take_off;
  take_off.kind = ActionKind::TakeOff;
  take_off.navigation.waypoints = {{0, 0, 20}};
  ExecutorOutputs out, during;
  exec.on_order({1, ExecutorOrderKind::Navigate, take_off, 0}, b.inputs(false), 0.0, out);
  b.vehicle.flight_state = FlightState::FlyingAuto;  // climbing, not yet at its altitude
  exec.step(b.inputs(true), 0.02, during);
  EXPECT_FALSE(during.velocity);
  EXPECT_FALSE(exec.avoiding());
}

TEST(ExecutorAvoidance, TheDroneSaysWhatItIsDoingInTransitWaitingAtItsStartThenShooting) {
  // Arrange: a go-to, then a lateral on a rail held at its start, then started at t = 1 s.
  Bench b;
  ShotExecutor exec(ExecutorSettings{});
  PlannedAction shot;
  shot.kind = ActionKind::Shoot;
  shot.index = 1;
  shot.shot.type = ShotType::Lateral;
  shot.shot.st_type = StType::Virtual;
  shot.shot.duration = 10;
  shot.shot.rt_path = {{0, 10, 0}, {40, 10, 0}};
  shot.shot.rt_speed = 2.0;
  shot.shot.params.y_0 = -10;
  shot.shot.params.z_0 = 10;
  ExecutorOutputs out, transit, waiting, shooting, idle;
  exec.on_order({1, ExecutorOrderKind::Navigate, go_to({{40, 0, 10}}), 0}, b.inputs(false), 0.0, out);
  // Act
  exec.step(b.inputs(false), 0.02, transit);
  exec.on_order({2, ExecutorOrderKind::PrepareShot, shot, 0}, b.inputs(false), 0.04, out);
  exec.step(b.inputs(false), 0.06, waiting);
  exec.on_order({3, ExecutorOrderKind::StartShot, shot, 1.0}, b.inputs(false), 0.08, out);
  exec.step(b.inputs(false), 1.5, shooting);
  exec.on_order({4, ExecutorOrderKind::Stop, PlannedAction{}, 0}, b.inputs(false), 1.6, out);
  exec.step(b.inputs(false), 1.62, idle);
  // Assert
  EXPECT_EQ(transit.role, AvoidanceRole::Transit);
  EXPECT_EQ(waiting.role, AvoidanceRole::Waiting);
  EXPECT_EQ(shooting.role, AvoidanceRole::Shooting);
  EXPECT_EQ(idle.role, AvoidanceRole::Idle);
}

}  // namespace
}  // namespace cf::executor
