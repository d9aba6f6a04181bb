#include "cf/ual/vehicle.hpp"

#include <gtest/gtest.h>

namespace cf::ual {
namespace {

// Records what the layer asks of the autopilot.
class RecordingLink final : public AutopilotLink {
 public:
  void send_command(const AutopilotCommand& c) override { commands.push_back(c.kind); }
  void send_velocity(const Vec3& v, double) override { velocities.push_back(v); }
  std::vector<AutopilotCommand::Kind> commands;
  std::vector<Vec3> velocities;
};

VehicleState state_in(FlightState fs) {
  VehicleState s;
  s.flight_state = fs;
  return s;
}

TEST(Vehicle, TakeOffArmsFirstAndIsRefusedInTheAir) {
  RecordingLink link;
  SimBackendVehicle v(VehicleSettings{}, link);
  v.on_backend_state(state_in(FlightState::LandedDisarmed), 0.0);
  ASSERT_TRUE(v.take_off(10, 0.0).ok());
  EXPECT_EQ(link.commands, (std::vector{AutopilotCommand::Kind::Arm, AutopilotCommand::Kind::TakeOff}));
  v.on_backend_state(state_in(FlightState::FlyingAuto), 0.1);
  const auto st = v.take_off(10, 0.1);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("take-off refused in flight state flying-auto"), std::string::npos);
}

TEST(Vehicle, NothingMovesBeforeTheAutopilotHasReportedAState) {
  RecordingLink link;
  SimBackendVehicle v(VehicleSettings{}, link);
  EXPECT_FALSE(v.take_off(10, 0.0).ok());
  EXPECT_TRUE(link.commands.empty());
}

TEST(Vehicle, VelocityAndGoToOnlyWhileFlying) {
  RecordingLink link;
  SimBackendVehicle v(VehicleSettings{}, link);
  v.on_backend_state(state_in(FlightState::LandedArmed), 0.0);
  EXPECT_FALSE(v.set_velocity(Vec3(1, 0, 0), 0, 0.0).ok());
  EXPECT_FALSE(v.go_to(Vec3(1, 0, 5), 0, 2, 0.0).ok());
  v.on_backend_state(state_in(FlightState::FlyingAuto), 0.1);
  EXPECT_TRUE(v.set_velocity(Vec3(1, 0, 0), 0, 0.1).ok());
  EXPECT_EQ(link.velocities.size(), 1u);
}

TEST(Vehicle, NonFiniteSetpointNeverReachesTheAutopilot) {
  RecordingLink link;
  SimBackendVehicle v(VehicleSettings{}, link);
  v.on_backend_state(state_in(FlightState::FlyingAuto), 0.0);
  EXPECT_FALSE(v.set_velocity(Vec3(std::nan(""), 0, 0), 0, 0.0).ok());
  EXPECT_TRUE(link.velocities.empty());
}

TEST(Vehicle, WatchdogHoldsHalfASecondAfterTheLastSetpoint) {
  RecordingLink link;
  SimBackendVehicle v(VehicleSettings{}, link);
  v.on_backend_state(state_in(FlightState::FlyingAuto), 1.0);
  ASSERT_TRUE(v.set_velocity(Vec3(1, 0, 0), 0, 1.0).ok());
  v.tick(1.45);
  EXPECT_TRUE(link.commands.empty());
  EXPECT_TRUE(v.state(1.45).setpoint_fresh);
  v.on_backend_state(state_in(FlightState::FlyingAuto), 1.5);
  v.tick(1.55);
  EXPECT_EQ(link.commands, (std::vector{AutopilotCommand::Kind::Hold}));
  EXPECT_EQ(v.watchdog_holds(), 1);
  EXPECT_FALSE(v.state(1.55).setpoint_fresh);
}

TEST(Vehicle, SilentAutopilotMeansEmergency) {
  RecordingLink link;
  SimBackendVehicle v(VehicleSettings{}, link);
  v.on_backend_state(state_in(FlightState::FlyingAuto), 0.0);
  v.tick(0.9);
  EXPECT_EQ(v.flight_state(), FlightState::FlyingAuto);
  v.tick(1.2);
  EXPECT_EQ(v.flight_state(), FlightState::Emergency);
}

TEST(Vehicle, TellsWhenTheAutopilotIsLostAndWhenItIsBackOnce) {
  // Arrange: flying on setpoints (the last at 0.9 s); its state stops at t=0.
  RecordingLink link;
  SimBackendVehicle v(VehicleSettings{}, link);
  v.on_backend_state(state_in(FlightState::FlyingAuto), 0.0);
  ASSERT_TRUE(v.set_velocity(Vec3(1, 0, 0), 0, 0.9).ok());
  // Act
  v.tick(1.2);
  v.tick(1.5);
  const auto lost = v.take_notices();
  v.on_backend_state(state_in(FlightState::FlyingAuto), 3.0);
  v.on_backend_state(state_in(FlightState::FlyingAuto), 3.02);
  const auto back = v.take_notices();
  // Assert: one notice each way; back, what it flew is forgotten (no hold from the watchdog, which
  // would be its stream's), and a new setpoint flies.
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].kind, VehicleNotice::Kind::AutopilotLost);
  EXPECT_EQ(lost[0].message, "no autopilot state for 1.20 s: emergency");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].kind, VehicleNotice::Kind::AutopilotBack);
  EXPECT_EQ(back[0].message, "the autopilot's state is back after 3.0 s: flying-auto");
  EXPECT_EQ(v.flight_state(), FlightState::FlyingAuto);
  v.tick(3.6);
  EXPECT_EQ(v.watchdog_holds(), 0);
  EXPECT_TRUE(v.set_velocity(Vec3(0, 1, 0), 0, 3.6).ok());
}

TEST(Vehicle, TellsTheFleetWhatItsDroneIsDoing) {
  // Arrange
  RecordingLink link;
  SimBackendVehicle v(VehicleSettings{}, link);
  v.on_backend_state(state_in(FlightState::LandedDisarmed), 0.0);
  EXPECT_EQ(v.state(0.0).role, AvoidanceRole::Idle);
  v.on_backend_state(state_in(FlightState::FlyingAuto), 0.1);
  // Act and assert: the setpoints' role while they come; the go-to's transit; idle when hovering.
  ASSERT_TRUE(v.set_velocity(Vec3(1, 0, 0), 0, 1.0, AvoidanceRole::Shooting).ok());
  EXPECT_EQ(v.state(1.1).role, AvoidanceRole::Shooting);
  v.on_backend_state(state_in(FlightState::FlyingAuto), 1.5);
  v.tick(1.6);  // the setpoints stopped: the watchdog holds
  EXPECT_EQ(v.state(1.6).role, AvoidanceRole::Idle);
  v.on_backend_state(state_in(FlightState::FlyingAuto), 2.0);
  ASSERT_TRUE(v.go_to(Vec3(10, 0, 5), 0, 2, 2.0).ok());
  EXPECT_EQ(v.state(2.0).role, AvoidanceRole::Transit);
  ASSERT_TRUE(v.set_velocity(Vec3(0, 0, 0), 0, 3.0, AvoidanceRole::Waiting).ok());
  EXPECT_EQ(v.state(3.0).role, AvoidanceRole::Waiting);
  ASSERT_TRUE(v.hold(3.2).ok());
  EXPECT_EQ(v.state(3.2).role, AvoidanceRole::Idle);
  v.on_backend_state(state_in(FlightState::Landing), 4.0);
  EXPECT_EQ(v.state(4.0).role, AvoidanceRole::Idle);
}

}  // namespace
}  // namespace cf::ual
