#include "cf/simulator/multirotor.hpp"

#include <gtest/gtest.h>

namespace cf::sim {
namespace {

constexpr double kDt = 0.001;

MultirotorModel airborne(const VehicleLimits& limits, double charge = 1.0) {
  MultirotorModel m(limits, BatteryModel{1200.0, 0.3, 0.03}, Vec3(0, 0, 10), charge);
  return m;
}

TEST(MultirotorModel, SmallVelocityStepIsFirstOrderWithItsTimeConstant) {
  // Arrange: 1 m/s step needs 1/0.3 = 3.3 m/s^2 < 4, so no acceleration limit: v(tau) = 1 - e^-1.
  VehicleLimits limits;
  auto m = airborne(limits);
  m.step(kDt, Vec3(0, 0, 0.5), 0, true);  // leave the ground
  // Act
  for (double t = 0; t < 0.3; t += kDt) m.step(kDt, Vec3(1, 0, 0.5), 0, true);
  // Assert
  EXPECT_NEAR(m.velocity().x(), 1.0 - std::exp(-1.0), 0.01);
}

TEST(MultirotorModel, LargeStepIsAccelerationLimited) {
  VehicleLimits limits;
  auto m = airborne(limits);
  m.step(kDt, Vec3(0, 0, 0.5), 0, true);
  for (double t = 0; t < 0.1; t += kDt) m.step(kDt, Vec3(10, 0, 0.5), 0, true);
  EXPECT_NEAR(m.velocity().head<2>().norm(), 0.4, 0.02);  // 4 m/s^2 for 0.1 s
  EXPECT_LE(m.acceleration().norm(), 4.0 + 1e-9);
}

TEST(MultirotorModel, SpeedIsCappedAtTheVehicleLimits) {
  VehicleLimits limits;
  auto m = airborne(limits);
  for (double t = 0; t < 10; t += kDt) m.step(kDt, Vec3(30, 0, 9), 0, true);
  EXPECT_NEAR(m.velocity().x(), 10.0, 1e-3);
  EXPECT_NEAR(m.velocity().z(), 3.0, 1e-3);
}

TEST(MultirotorModel, HoverDrainsBatteryInProportionToTimeAndSpeedDrainsMore) {
  VehicleLimits limits;
  auto hover = airborne(limits);
  auto fast = airborne(limits);
  hover.step(kDt, Vec3(0, 0, 0.5), 0, true);
  fast.step(kDt, Vec3(0, 0, 0.5), 0, true);
  for (double t = 0; t < 60; t += kDt) {
    hover.step(kDt, Vec3::Zero(), 0, true);
    fast.step(kDt, Vec3(10, 0, 0), 0, true);
  }
  // 60 s of hover out of 1200 s endurance: 5 %. Full speed costs up to 30 % more.
  EXPECT_NEAR(1.0 - hover.battery(), 0.05, 0.001);
  EXPECT_GT(1.0 - fast.battery(), 0.062);
  EXPECT_LT(1.0 - fast.battery(), 0.066);
}

TEST(SimAutopilot, TakesOffToAltitudeThenLandsAndDisarms) {
  VehicleLimits limits;
  MultirotorModel m(limits, BatteryModel{}, Vec3(5, 5, 0), 1.0);
  SimAutopilot ap(m, AutopilotSettings{});
  double t = 0;
  ap.take_off(10, t);
  EXPECT_EQ(ap.flight_state(), FlightState::TakingOff);
  for (; t < 15; t += 0.01) ap.step(t, 0.01);
  EXPECT_EQ(ap.flight_state(), FlightState::FlyingAuto);
  EXPECT_NEAR(m.position().z(), 10.0, 0.3);
  EXPECT_NEAR(m.position().x(), 5.0, 0.01);
  ap.land();
  for (; t < 30; t += 0.01) ap.step(t, 0.01);
  EXPECT_EQ(ap.flight_state(), FlightState::LandedDisarmed);
  EXPECT_TRUE(m.on_ground());
}

TEST(SimAutopilot, GoToArrivesWithinHalfAMetre) {
  VehicleLimits limits;
  MultirotorModel m(limits, BatteryModel{}, Vec3(0, 0, 0), 1.0);
  SimAutopilot ap(m, AutopilotSettings{});
  double t = 0;
  ap.take_off(10, t);
  for (; t < 8; t += 0.01) ap.step(t, 0.01);
  ap.go_to(Vec3(40, -30, 12), 1.0, 5.0);
  for (; t < 30; t += 0.01) ap.step(t, 0.01);
  EXPECT_LT((m.position() - Vec3(40, -30, 12)).norm(), 0.5);
  EXPECT_NEAR(m.yaw(), 1.0, 0.05);
}

}  // namespace
}  // namespace cf::sim
