#include "cf/common/shot_geometry.hpp"

#include <gtest/gtest.h>

namespace cf {
namespace {

ShotSpec lateral_shot() {
  ShotSpec s;
  s.type = ShotType::Lateral;
  s.st_type = StType::Virtual;
  s.duration = 20;
  s.rt_path = {{0, 0, 0}, {40, 0, 0}};
  s.rt_speed = 2.0;
  s.params.y_0 = -10;
  s.params.z_0 = 5;
  return s;
}

TEST(ShotGeometry, LateralKeepsConstantSideOffsetAndRtVelocity) {
  const ShotSpec shot = lateral_shot();
  const ShotGeometry g(shot);
  const VirtualTrajectory rt(shot);
  for (double tau : {0.0, 5.0, 10.0, 19.0}) {
    const RtFrame f = rt.frame_at(tau);
    const ShotReference ref = g.reference(f, rt.frame_at(0), tau, f.origin);
    // RT moving east at 2 m/s: drone 10 m to its right (south), 5 m up.
    EXPECT_NEAR(ref.position.x(), 2.0 * tau, 1e-9);
    EXPECT_NEAR(ref.position.y(), -10.0, 1e-9);
    EXPECT_NEAR(ref.position.z(), 5.0, 1e-9);
    EXPECT_TRUE(ref.velocity.isApprox(Vec3(2, 0, 0)));
    // Looking at the RT: north (+90 deg), 5 m down over 10 m.
    EXPECT_NEAR(ref.yaw, kPi / 2, 1e-9);
    EXPECT_NEAR(ref.camera_direction.z(), -5.0 / std::sqrt(125.0), 1e-9);
  }
}

TEST(ShotGeometry, StaticHoversAboveRtStartAndRampsPanTilt) {
  ShotSpec s;
  s.type = ShotType::Static;
  s.st_type = StType::None;
  s.duration = 10;
  s.rt_path = {{3, 4, 0}};
  s.rt_heading_deg = 90;
  s.params = {.pan_s = 0, .tilt_s = 10, .pan_e = 90, .tilt_e = 30, .z_0 = 12};
  const ShotGeometry g(s);
  const VirtualTrajectory rt(s);
  const ShotReference mid = g.reference(rt.frame_at(5), rt.frame_at(0), 5.0, std::nullopt);
  EXPECT_TRUE(mid.position.isApprox(Vec3(3, 4, 12)));
  EXPECT_TRUE(mid.velocity.isZero());
  // Half-way: pan 45 deg from the RT X axis (north) -> heading 135 deg; tilt 20 deg below the horizon.
  EXPECT_NEAR(mid.yaw, deg2rad(135), 1e-9);
  EXPECT_NEAR(std::asin(-mid.camera_direction.z()), deg2rad(20), 1e-9);
}

TEST(ShotGeometry, OrbitRadiusIsConstant) {
  ShotSpec s;
  s.type = ShotType::Orbit;
  s.st_type = StType::Virtual;
  s.duration = 30;
  s.rt_path = {{10, 10, 0}};
  s.params.r_0 = 15;
  s.params.azimuth_s = 0;
  s.params.angular_speed = 6;
  s.params.z_0 = 8;
  const ShotGeometry g(s);
  const VirtualTrajectory rt(s);
  for (double tau = 0; tau < 30; tau += 3) {
    const ShotReference ref = g.reference(rt.frame_at(tau), rt.frame_at(0), tau, Vec3(10, 10, 0));
    EXPECT_NEAR((ref.position - Vec3(10, 10, 8)).norm(), 15.0, 1e-9);
    EXPECT_NEAR(ref.velocity.norm(), 15.0 * deg2rad(6), 1e-9);  // v = r * omega
  }
}

TEST(VirtualTrajectory, StopsAtTheEndOfTheRail) {
  const ShotSpec shot = lateral_shot();
  const VirtualTrajectory rt(shot);
  const RtFrame end = rt.frame_at(100);
  EXPECT_TRUE(end.origin.isApprox(Vec3(40, 0, 0)));
  EXPECT_TRUE(end.velocity.isZero());
  EXPECT_NEAR(end.heading, 0.0, 1e-12);
}

}  // namespace
}  // namespace cf
