#include "cf/common/shots/shot_geometry.hpp"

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

namespace cf {
namespace {

ShotSpec moving(ShotType type, double duration = 20) {
  ShotSpec s;
  s.type = type;
  s.st_type = StType::Virtual;
  s.duration = duration;
  s.rt_path = {{0, 0, 0}, {200, 0, 0}};  // east at 2 m/s
  s.rt_speed = 2.0;
  return s;
}

ShotReference at(const ShotSpec& s, double tau) {
  const ShotGeometry g(s);
  const VirtualTrajectory rt(s);
  const RtFrame f = rt.frame_at(tau);
  return g.reference(f, rt.frame_at(0), tau, f.origin);
}

TEST(ShotTypes, OrbitKeepsItsRadiusAndTurnsAtTheAskedAzimuthRate) {
  ShotSpec s = moving(ShotType::Orbit, 30);
  s.rt_path = {{50, 50, 0}};
  s.params.r_0 = 20, s.params.azimuth_s = 90, s.params.angular_speed = 3, s.params.z_0 = 10;
  double prev_az = kPi / 2;
  for (double tau = 0.5; tau < 30; tau += 0.5) {
    const ShotReference r = at(s, tau);
    const Vec3 rel = r.position - Vec3(50, 50, 10);
    EXPECT_NEAR(rel.norm(), 20.0, 0.2);  // within 1 %
    const double az = std::atan2(rel.y(), rel.x());
    EXPECT_NEAR(rad2deg(wrap_angle(az - prev_az)) / 0.5, 3.0, 1e-6);  // deg/s
    prev_az = az;
    EXPECT_NEAR(wrap_angle(r.yaw - (az + kPi / 2)), 0.0, 1e-9);  // flying along the tangent
  }
}

TEST(ShotTypes, ChaseDistanceRampsLinearlyFromXsToXe) {
  ShotSpec s = moving(ShotType::Chase);
  s.params.x_s = -20, s.params.x_e = -8, s.params.z_0 = 4;
  for (double tau : {0.0, 5.0, 10.0, 20.0}) {
    const ShotReference r = at(s, tau);
    EXPECT_NEAR(r.position.x() - 2 * tau, -20 + 12 * tau / 20, 1e-9);  // behind the RT, closing in
    EXPECT_NEAR(r.position.y(), 0.0, 1e-12);
    EXPECT_NEAR(r.position.z(), 4.0, 1e-12);
    EXPECT_NEAR(r.yaw, 0.0, 1e-12);  // along the trailer heading
  }
  EXPECT_NEAR(at(s, 10).velocity.x(), 2.0 + 12.0 / 20.0, 1e-9);
}

TEST(ShotTypes, LeadStaysAheadAndLooksBack) {
  ShotSpec s = moving(ShotType::Lead);
  s.params.x_s = 15, s.params.x_e = 15, s.params.z_0 = 2;
  const ShotReference r = at(s, 8);
  EXPECT_NEAR(r.position.x(), 16 + 15, 1e-9);
  EXPECT_NEAR(std::abs(r.yaw), kPi, 1e-9);
}

TEST(ShotTypes, FlybyPassesAtConstantSideDistance) {
  ShotSpec s = moving(ShotType::Flyby);
  s.params.x_s = -10, s.params.x_e = 10, s.params.y_0 = 6, s.params.z_0 = 3;
  for (double tau : {0.0, 10.0, 20.0}) {
    const ShotReference r = at(s, tau);
    EXPECT_NEAR(r.position.y(), 6.0, 1e-12);
    EXPECT_NEAR(r.position.x() - 2 * tau, -10 + tau, 1e-9);
  }
}

TEST(ShotTypes, ElevatorMovesPurelyVertically) {
  ShotSpec s = moving(ShotType::Elevator, 10);
  s.rt_path = {{5, 5, 0}};
  s.params.z_s = 2, s.params.z_e = 22;
  for (double tau : {0.0, 2.5, 5.0, 10.0}) {
    const ShotReference r = at(s, tau);
    EXPECT_NEAR(r.position.x(), 5.0, 1e-12);
    EXPECT_NEAR(r.position.y(), 5.0, 1e-12);
    EXPECT_NEAR(r.position.z(), 2 + 2 * tau, 1e-9);
  }
  const ShotReference mid = at(s, 5);
  EXPECT_NEAR(mid.velocity.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(mid.velocity.z(), 2.0, 1e-12);
}

TEST(ShotTypes, EstablishEndsAtXeZeInFrontOfTheRt) {
  ShotSpec s = moving(ShotType::Establish, 15);
  s.params.x_s = 40, s.params.x_e = 10, s.params.z_s = 25, s.params.z_e = 5;
  const ShotReference end = at(s, 15);
  EXPECT_NEAR(end.position.x() - 30.0, 10.0, 1e-9);  // RT at x = 30 after 15 s
  EXPECT_NEAR(end.position.z(), 5.0, 1e-9);
  const ShotReference start = at(s, 0);
  EXPECT_NEAR(start.position.x(), 40.0, 1e-9);
  EXPECT_NEAR(start.position.z(), 25.0, 1e-9);
}

TEST(ShotTypes, FlyThroughFollowsEveryLegOfABentRailRoundingItsCorners) {
  // Arrange: 100 m of rail with two right-angle corners; a bar of 5 m rounds them at 7.5 m.
  ShotSpec s;
  s.type = ShotType::FlyThrough;
  s.st_type = StType::None;
  s.duration = 40;
  s.rt_path = {{0, 0, 0}, {30, 0, 0}, {30, 40, 0}, {0, 40, 0}};
  s.rt_speed = 2.5;
  s.params.z_0 = 7;
  const ShotGeometry g(s);
  const VirtualTrajectory rt(s);
  ASSERT_DOUBLE_EQ(rail_corner_radius(s), 7.5);
  const auto at = [&](double tau) { return g.reference(rt.frame_at(tau), rt.frame_at(0), tau, std::nullopt).position; };
  // Act
  double nearest_first = 1e9, nearest_second = 1e9;
  for (double tau = 0; tau <= 40; tau += 0.01) {
    nearest_first = std::min(nearest_first, (at(tau) - Vec3(30, 0, 7)).norm());
    nearest_second = std::min(nearest_second, (at(tau) - Vec3(30, 40, 7)).norm());
  }
  // Assert: it starts and ends on the waypoints and passes each corner between where circles of radius R
  // and 2R would (the corner's curvature peaks at 1 / R and averages half of it).
  EXPECT_NEAR((at(0) - Vec3(0, 0, 7)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((at(40) - Vec3(0, 40, 7)).norm(), 0.0, 1e-9);
  for (const double d : {nearest_first, nearest_second}) {
    EXPECT_GT(d, 7.5 * (std::sqrt(2.0) - 1.0));
    EXPECT_LT(d, 15.0 * (std::sqrt(2.0) - 1.0));
  }
}

}  // namespace
}  // namespace cf
