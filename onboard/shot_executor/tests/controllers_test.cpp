#include "cf/shot_executor/controllers.hpp"

#include <gtest/gtest.h>

namespace cf::executor {
namespace {

TEST(DroneTrackingController, FeedForwardPlusProportionalIsExactForHandNumbers) {
  TrackingGains g;
  g.kp = 0.5;
  g.kp_z = 1.0;
  g.max_acceleration = 1e9;
  DroneTrackingController c(g);
  ShotReference ref;
  ref.position = Vec3(10, 0, 5);
  ref.velocity = Vec3(2, 0, 0);
  ref.yaw = 0.5;
  // 2 m behind the reference and 1 m low: v = 2 + 0.5 * 2 = 3 east, 1.0 * 1 up.
  const VelocityCommand cmd = c.update(Vec3(8, 0, 4), 0.3, ref, 0.1, 0.02);
  EXPECT_NEAR(cmd.velocity.x(), 3.0, 1e-12);
  EXPECT_NEAR(cmd.velocity.z(), 1.0, 1e-12);
  EXPECT_NEAR(cmd.yaw_rate, 0.1 + 1.5 * 0.2, 1e-12);
}

TEST(DroneTrackingController, SaturatesSpeedAndLimitsCommandRate) {
  TrackingGains g;
  DroneTrackingController c(g);
  ShotReference ref;
  ref.position = Vec3(1000, 0, 0);
  const VelocityCommand first = c.update(Vec3::Zero(), 0, ref, 0, 0.02);
  EXPECT_NEAR(first.velocity.norm(), g.max_acceleration * 0.02, 1e-12);  // 0.08 m/s after one step
  VelocityCommand cmd;
  for (int i = 0; i < 500; ++i) cmd = c.update(Vec3::Zero(), 0, ref, 0, 0.02);
  EXPECT_NEAR(cmd.velocity.norm(), g.max_speed, 1e-9);
}

TEST(DroneTrackingController, TracksAConstantVelocityReferenceWithNoSteadyError) {
  // A first-order vehicle (tau 0.3 s) following the command, reference moving at 3 m/s.
  DroneTrackingController c(TrackingGains{});
  Vec3 p(0, -2, 0), v = Vec3::Zero();
  const double dt = 0.02;
  double err = 0;
  for (int i = 0; i < 1500; ++i) {
    const double t = i * dt;
    ShotReference ref;
    ref.position = Vec3(3 * t, 0, 0);
    ref.velocity = Vec3(3, 0, 0);
    const VelocityCommand cmd = c.update(p, 0, ref, 0, dt);
    v += (cmd.velocity - v) * (dt / 0.3);
    p += v * dt;
    err = (p - Vec3(3 * (t + dt), 0, 0)).norm();
  }
  EXPECT_LT(err, 0.05);
}

TEST(GimbalAttitudeController, ConvergesOnSo3FromA40DegreeError) {
  GimbalAttitudeController c(GimbalGains{});
  const Mat3 desired = level_look_rotation(Vec3(1, 1, -0.5), 0);
  Mat3 r = level_look_rotation(Vec3(1, 0, 0), 0);
  const double dt = 0.02;
  for (int i = 0; i < 150; ++i) {  // 3 s
    const Vec3 w = c.update(r, desired, dt, false, 0.0);
    if (w.norm() > 1e-12) r = Eigen::AngleAxisd(w.norm() * dt, w.normalized()).toRotationMatrix() * r;
  }
  const double err = Eigen::AngleAxisd(r * desired.transpose()).angle();
  EXPECT_LT(rad2deg(err), 0.5);
}

TEST(GimbalAttitudeController, TurnsAroundFromFacingAwayFromItsTarget) {
  // 179 deg from the desired attitude, body facing north: the turn runs at kp * shaping_step
  // (6 * 0.35 = 2.1 rad/s) through the front of the body and settles on the target.
  GimbalAttitudeController c(GimbalGains{});
  const double body_yaw = deg2rad(90.0);
  const Mat3 desired = level_look_rotation(Vec3(-1, 0.02, 0), 0);
  Mat3 r = level_look_rotation(Vec3(1, 0, 0), 0);
  const Vec3 first = c.update(r, desired, 0.02, false, body_yaw);
  EXPECT_NEAR(first.z(), 2.1, 1e-9);
  for (int i = 0; i < 150; ++i) {
    const Vec3 w = c.update(r, desired, 0.02, false, body_yaw);
    if (w.norm() > 1e-12) r = Eigen::AngleAxisd(w.norm() * 0.02, w.normalized()).toRotationMatrix() * r;
  }
  EXPECT_LT(rad2deg(Eigen::AngleAxisd(Mat3(r * desired.transpose())).angle()), 0.5);
}

TEST(GimbalAttitudeController, TurnsThePanThroughTheFrontNeverAcrossTheStopBehindTheBody) {
  // Body facing east; camera at pan -175 deg, wanted at +170 deg: the short way (15 deg) crosses the
  // stop behind the body, so the pan turns +345 deg through the front instead, pinned or not.
  GimbalAttitudeController c(GimbalGains{});
  const Mat3 current = level_look_rotation(direction_from_pan_tilt(deg2rad(-175), deg2rad(10)), 0);
  const Mat3 desired = level_look_rotation(direction_from_pan_tilt(deg2rad(170), deg2rad(10)), 0);
  EXPECT_GT(c.update(current, desired, 0.02, false, 0.0).z(), 1.0);
  EXPECT_GT(c.update(current, desired, 0.02, true, 0.0).z(), 1.0);
}

TEST(GimbalAttitudeController, LeavesTheNadirWithTheHorizonLevel) {
  // Straight down with the camera top to the north, to 30 deg down looking south (the orbit after an
  // elevator): a 180 deg pan. The geodesic would roll the camera past any roll stop; the shaped turn
  // keeps the horizon within a few degrees of level all the way.
  GimbalAttitudeController c(GimbalGains{});
  Mat3 r = pan_tilt_rotation({deg2rad(90), deg2rad(90)});
  const Mat3 desired = pan_tilt_rotation({deg2rad(-90), deg2rad(30)});
  double worst_roll = 0.0;
  for (int i = 0; i < 200; ++i) {  // 4 s
    const Vec3 w = c.update(r, desired, 0.02, false, 0.0);
    if (w.norm() > 1e-12) r = Eigen::AngleAxisd(w.norm() * 0.02, w.normalized()).toRotationMatrix() * r;
    worst_roll = std::max(worst_roll, rad2deg(std::asin(std::abs(r.col(1).z()))));
  }
  EXPECT_LT(worst_roll, 5.0);
  EXPECT_LT(rad2deg(Eigen::AngleAxisd(Mat3(r * desired.transpose())).angle()), 0.5);
}

TEST(GimbalAttitudeController, IntegralDoesNotWindUpAtAJointLimit) {
  GimbalAttitudeController c(GimbalGains{});
  const Mat3 desired = level_look_rotation(Vec3(0, 1, 0), 0);
  const Mat3 stuck = level_look_rotation(Vec3(1, 0, 0), 0);
  for (int i = 0; i < 500; ++i) c.update(stuck, desired, 0.02, true, 0.0);
  EXPECT_NEAR(c.integral().norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace cf::executor
