// The simulated gimbal managers' frames, with angles worked by hand: ArduPilot's servo mount and its
// first-order lean correction, PX4's joints relative to the body.
#include "cf/simulator/gimbal_manager.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <optional>

#include "cf/common/mavlink/ned.hpp"

namespace cf::sim {
namespace {

namespace mav = cf::mavlink;

constexpr std::uint32_t kRollPitchLockedYawInVehicle = 4 | 8 | 32;
const Vec3 kNoRates = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());

// A body (FLU to ENU) of aeronautical angles in degrees (roll right, pitch up, yaw from north).
Quat body_of(double roll, double pitch, double yaw) {
  return mav::attitude_ned_to_enu(Quat(mav::from_euler_zyx({deg2rad(roll), deg2rad(pitch), deg2rad(yaw)})));
}
// GIMBAL_MANAGER_SET_ATTITUDE's q of Euler angles in degrees.
Quat angles(double roll, double pitch, double yaw) {
  return Quat(mav::from_euler_zyx({deg2rad(roll), deg2rad(pitch), deg2rad(yaw)}));
}
// Where a camera (FLU to ENU) looks: degrees below the horizon, and its bearing from north.
double depression(const Mat3& camera) {
  return rad2deg(std::asin(-camera.col(0).z()));
}
double bearing(const Mat3& camera) {
  return rad2deg(std::atan2(camera.col(0).x(), camera.col(0).y()));
}

// Where ArduPilot's servo mount on a body at `body` points the camera when asked for `asked`.
std::optional<Mat3> servo_mount_camera(const Quat& body, const Quat& asked) {
  SimGimbalManager m(mav::Autopilot::ArduPilot);
  m.set_attitude(kRollPitchLockedYawInVehicle, asked, kNoRates, body, 0.0);
  return m.target(body, 0.1);
}

TEST(ArduPilotServoMount, ALevelBodyPointsTheCameraAtTheAnglesAsked) {
  // Arrange: the body level, heading 30 degrees; asked 25 degrees down, 60 right of the nose.
  const Quat body = body_of(0, 0, 30);
  // Act
  const auto camera = servo_mount_camera(body, angles(0, -25, 60));
  // Assert
  ASSERT_TRUE(camera);
  EXPECT_NEAR(depression(*camera), 25.0, 1e-9);
  EXPECT_NEAR(bearing(*camera), 90.0, 1e-9);
}

TEST(ArduPilotServoMount, ALeanAboutOneJointsAxisIsTakenOutExactly) {
  // Arrange: nose up 10 degrees, camera asked 30 down straight ahead: the tilt servo goes to 40 down.
  const Quat body = body_of(0, 10, 0);
  // Act
  const auto camera = servo_mount_camera(body, angles(0, -30, 0));
  const Vec3 joints = mav::euler_zyx(mav::relative_to_body(body, *camera));
  // Assert
  EXPECT_NEAR(rad2deg(joints.y()), -40.0, 1e-9);
  EXPECT_NEAR(depression(*camera), 30.0, 1e-9);
}

TEST(ArduPilotServoMount, ARollWithTheCameraAsideIsTakenByTheTiltServo) {
  // Arrange: rolled 10 degrees right, camera asked 30 down, 90 right of the nose: the lean turned into
  // the mount's yaw is a pitch of -10, so the tilt servo goes to 20 down and the body's roll adds 10.
  const Quat body = body_of(10, 0, 0);
  // Act
  const auto camera = servo_mount_camera(body, angles(0, -30, 90));
  const Vec3 joints = mav::euler_zyx(mav::relative_to_body(body, *camera));
  // Assert
  EXPECT_NEAR(rad2deg(joints.y()), -20.0, 1e-9);
  EXPECT_NEAR(depression(*camera), 30.0, 1e-9);
  EXPECT_NEAR(bearing(*camera), 90.0, 1e-9);
}

TEST(ArduPilotServoMount, ALeanAcrossTheJointsLeavesTheCameraDegreesOff) {
  // Arrange: rolled 15 degrees, the camera asked 40 down at 45 degrees from the nose: the first-order
  // correction subtracts angles that do not commute.
  const Quat body = body_of(15, 0, 0);
  // Act
  const auto camera = servo_mount_camera(body, angles(0, -40, 45));
  // Assert
  const Mat3 asked = mav::attitude_ned_to_enu(angles(0, -40, 45)).toRotationMatrix();
  const double off = rad2deg(angle_between(camera->col(0), asked.col(0)));
  EXPECT_GT(off, 5.0);
  EXPECT_LT(off, 7.0);
}

TEST(ArduPilotServoMount, ReportsItsServosAnglesRelativeToTheBody) {
  // Arrange: nose up 10 degrees, the camera 40 degrees down from the body's nose.
  SimGimbalManager m(mav::Autopilot::ArduPilot);
  const Quat body = body_of(0, 10, 0);
  const Mat3 camera = mav::camera_of(body, angles(0, -40, 0).toRotationMatrix());
  // Act
  const auto report = m.report(camera, body);
  // Assert
  EXPECT_NEAR(rad2deg(mav::euler_zyx(report.q.toRotationMatrix()).y()), -40.0, 1e-9);
  EXPECT_EQ(report.flags, kRollPitchLockedYawInVehicle);
}

TEST(Px4GimbalOutputs, TakeTheAnglesAsJointsRelativeToTheBody) {
  // Arrange: rolled 10 degrees; asked 30 down, 90 right, flags saying earth-frame locks.
  SimGimbalManager m(mav::Autopilot::Px4);
  const Quat body = body_of(10, 0, 0);
  m.set_attitude(4 | 8 | 16, angles(0, -30, 90), kNoRates, body, 0.0);
  // Act
  const auto camera = m.target(body, 0.1);
  // Assert: the joints as asked, so the roll adds to the camera's look down (and 45 is PX4's pitch range).
  EXPECT_NEAR(depression(*camera), 40.0, 1e-9);
}

}  // namespace
}  // namespace cf::sim
