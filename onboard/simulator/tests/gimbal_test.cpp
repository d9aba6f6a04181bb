#include "cf/simulator/gimbal.hpp"

#include <gtest/gtest.h>

namespace cf::sim {
namespace {

TEST(GimbalModel, InertialRateCommandIntegratesToPan) {
  GimbalModel g(GimbalLimits{});
  const Quat body = Quat::Identity();
  g.reset(body);
  for (double t = 0; t < 1.0; t += 0.001) g.step(0.001, Vec3(0, 0, 0.5), body);
  // 0.5 rad/s for 1 s, minus the 0.04 s first-order lag: 0.5 * (1 - 0.04) = 0.48 rad.
  EXPECT_NEAR(g.joints().z(), 0.48, 0.005);
}

TEST(GimbalModel, TiltStopsAtItsJointLimit) {
  GimbalLimits limits;
  GimbalModel g(limits);
  const Quat body = Quat::Identity();
  g.reset(body);
  // Camera y axis is left; a positive rate about it pitches the optical axis down.
  for (double t = 0; t < 3.0; t += 0.001) g.step(0.001, Vec3(0, 1.0, 0), body);
  EXPECT_NEAR(g.joints().y(), limits.tilt_max, 1e-6);
  EXPECT_TRUE(g.at_limit());
}

TEST(GimbalModel, CameraHoldsItsInertialAttitudeWhileTheBodyYaws) {
  GimbalModel g(GimbalLimits{});
  g.reset(Quat::Identity());
  const Mat3 before = g.camera();
  const Quat yawed(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  g.step(0.01, Vec3::Zero(), yawed);
  EXPECT_TRUE(g.camera().isApprox(before, 1e-6));
  EXPECT_NEAR(g.joints().z(), -0.3, 1e-6);  // a damped least-squares solve: exact to 1e-6 rad
}

TEST(GimbalModel, AtTheNadirATurnAboutTheVerticalIsMadeByThePanNotTheRoll) {
  // Tilt 90 deg: pan and roll turn about the same axis (gimbal lock). 1 rad about the vertical must end
  // as pan, with the roll near 0 (a roll joint taking half of it would sit on its 40 deg stop).
  GimbalModel g(GimbalLimits{});
  const Quat body = Quat::Identity();
  g.reset(body);
  for (double t = 0; t < 1.6; t += 0.001) g.step(0.001, Vec3(0, t < 1.5 ? 1.0 : 0.0, 0), body);  // tilt down
  ASSERT_NEAR(rad2deg(g.joints().y()), 85.9, 0.5);  // 1.5 rad = 85.9 deg (the lag's share returns)
  for (double t = 0; t < 1.0; t += 0.001) g.step(0.001, Vec3(0, 0, 1.0), body);
  EXPECT_LT(std::abs(rad2deg(g.joints().x())), 2.0);
  EXPECT_NEAR(g.joints().z(), 1.0, 0.1);
  EXPECT_FALSE(g.at_limit());
}

TEST(GimbalModel, ARollBeyondItsStopIsHeldThereAndReported) {
  GimbalLimits limits;
  GimbalModel g(limits);
  const Quat body = Quat::Identity();
  g.reset(body);
  for (double t = 0; t < 1.0; t += 0.001) g.step(0.001, Vec3(1.0, 0, 0), body);  // roll about the optical axis
  EXPECT_NEAR(g.joints().x(), limits.roll_limit, 1e-9);
  EXPECT_TRUE(g.at_limit());
}

}  // namespace
}  // namespace cf::sim
