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
  EXPECT_TRUE(g.camera().isApprox(before, 1e-9));
  EXPECT_NEAR(g.joints().z(), -0.3, 1e-9);
}

}  // namespace
}  // namespace cf::sim
