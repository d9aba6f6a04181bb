#include "cf/common/geometry.hpp"

#include <gtest/gtest.h>

namespace cf {
namespace {

double degrees_between(const Vec3& a, const Vec3& b) {
  return rad2deg(angle_between(a, b));
}

TEST(LevelLookRotation, KeepsTheHorizonLevelAwayFromTheVertical) {
  const Mat3 r = level_look_rotation(Vec3(1, 1, -1), 0.0);
  EXPECT_NEAR(r.col(1).z(), 0.0, 1e-12);                              // y horizontal
  EXPECT_NEAR(degrees_between(r.col(0), Vec3(1, 1, -1)), 0.0, 1e-9);  // x on the line of sight
  EXPECT_NEAR((r.transpose() * r - Mat3::Identity()).norm(), 0.0, 1e-12);
  EXPECT_GT(r.col(2).z(), 0.0);  // z up
}

TEST(LevelLookRotation, StraightDownTheCameraTopFacesTheFallbackHeading) {
  const Mat3 r = level_look_rotation(Vec3(0, 0, -1), deg2rad(90.0));  // drone facing north
  EXPECT_NEAR(degrees_between(r.col(2), Vec3(0, 1, 0)), 0.0, 1e-9);
}

TEST(LevelLookRotation, NearTheNadirTheAzimuthOfTheLineOfSightDoesNotSpinThePan) {
  // Target 1 cm beside the point 4 m below, first east then west of it: without the cone the camera
  // would turn by 180 deg about its axis; within it the turn is 180 * (0.0025 / sin 10 deg) = 2.6 deg.
  const Mat3 east = level_look_rotation(Vec3(0.01, 0, -4), deg2rad(90.0));
  const Mat3 west = level_look_rotation(Vec3(-0.01, 0, -4), deg2rad(90.0));
  EXPECT_LT(degrees_between(east.col(1), west.col(1)), 2.7);
  EXPECT_GT(degrees_between(east.col(1), west.col(1)), 2.5);
}

TEST(LevelLookRotation, IsContinuousAtTheEdgeOfTheNadirCone) {
  const double inside = kNadirCone - 1e-6, outside = kNadirCone + 1e-6;
  const Vec3 a = direction_from_pan_tilt(deg2rad(200.0), kPi / 2 - inside);
  const Vec3 b = direction_from_pan_tilt(deg2rad(200.0), kPi / 2 - outside);
  const Mat3 ra = level_look_rotation(a, 0.0), rb = level_look_rotation(b, 0.0);
  EXPECT_LT(rad2deg(Eigen::AngleAxisd(Mat3(ra * rb.transpose())).angle()), 0.01);
}

TEST(PanTilt, RoundTripsThroughTheNadirAndOverTheTop) {
  for (const double tilt_deg : {-30.0, 0.0, 45.0, 89.9, 90.0, 95.0, 100.0}) {
    const PanTilt pt{deg2rad(130.0), deg2rad(tilt_deg)};
    const PanTilt back = pan_tilt_of(pan_tilt_rotation(pt));
    EXPECT_NEAR(rad2deg(back.pan), 130.0, 1e-9) << tilt_deg;
    EXPECT_NEAR(rad2deg(back.tilt), tilt_deg, 1e-9) << tilt_deg;
  }
}

TEST(PanTilt, MatchesTheLevelLookRotationOfADirection) {
  const PanTilt pt = pan_tilt_of(level_look_rotation(direction_from_pan_tilt(deg2rad(-60.0), deg2rad(25.0)), 0.0));
  EXPECT_NEAR(rad2deg(pt.pan), -60.0, 1e-9);
  EXPECT_NEAR(rad2deg(pt.tilt), 25.0, 1e-9);
}

}  // namespace
}  // namespace cf
