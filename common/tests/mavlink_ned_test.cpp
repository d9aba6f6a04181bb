#include <gtest/gtest.h>

#include <random>

#include "cf/common/mavlink/ned.hpp"

namespace cf::mavlink {
namespace {

TEST(Ned, PositionsSwapNorthAndEastAndTurnUpDown) {
  // 10 m east, 20 m north, 5 m up is 20 m north, 10 m east, 5 m "down" of -5.
  EXPECT_TRUE(enu_to_ned(Vec3(10, 20, 5)).isApprox(Vec3(20, 10, -5)));
  EXPECT_TRUE(ned_to_enu(Vec3(20, 10, -5)).isApprox(Vec3(10, 20, 5)));
}

TEST(Ned, HeadingsByHand) {
  // Facing north: ENU 90 deg, NED 0. Facing east: ENU 0, NED 90. Facing west: ENU 180, NED -90.
  EXPECT_NEAR(yaw_enu_to_ned(kPi / 2), 0.0, 1e-12);
  EXPECT_NEAR(yaw_enu_to_ned(0.0), kPi / 2, 1e-12);
  EXPECT_NEAR(yaw_enu_to_ned(kPi), -kPi / 2, 1e-12);
  EXPECT_NEAR(yaw_ned_to_enu(-kPi / 2), kPi, 1e-12);
}

TEST(Ned, AttitudesByHand) {
  // A level drone facing north: identity in NED/FRD; in ENU/FLU its forward axis is north (0, 1, 0),
  // its left axis west (-1, 0, 0), its up axis up.
  const Mat3 r = attitude_ned_to_enu(Quat::Identity()).toRotationMatrix();
  EXPECT_TRUE((r * Vec3::UnitX()).isApprox(Vec3(0, 1, 0), 1e-12));
  EXPECT_TRUE((r * Vec3::UnitY()).isApprox(Vec3(-1, 0, 0), 1e-12));
  EXPECT_TRUE((r * Vec3::UnitZ()).isApprox(Vec3(0, 0, 1), 1e-12));
  // Facing east and pitched 30 deg nose up in NED (yaw 90, pitch 30): its forward axis in ENU is east
  // and up: (cos 30, 0, sin 30).
  const Quat ned = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(kPi / 6, Vec3::UnitY()));
  const Vec3 forward = attitude_ned_to_enu(ned) * Vec3::UnitX();
  EXPECT_TRUE(forward.isApprox(Vec3(std::cos(kPi / 6), 0, std::sin(kPi / 6)), 1e-12)) << forward.transpose();
}

TEST(Ned, EveryConversionRoundTrips) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const Vec3 v(100 * u(rng), 100 * u(rng), 100 * u(rng));
    EXPECT_TRUE(ned_to_enu(enu_to_ned(v)).isApprox(v));
    const double yaw = kPi * u(rng);
    EXPECT_NEAR(wrap_angle(yaw_ned_to_enu(yaw_enu_to_ned(yaw)) - yaw), 0.0, 1e-12);
    const Quat q = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    EXPECT_NEAR(attitude_enu_to_ned(attitude_ned_to_enu(q)).angularDistance(q), 0.0, 1e-9);
    // The heading of an attitude converts as a yaw does.
    const Vec3 f = q * Vec3::UnitX();
    const Vec3 f_enu = attitude_ned_to_enu(q) * Vec3::UnitX();
    if (std::hypot(f.x(), f.y()) > 0.1) {
      EXPECT_NEAR(wrap_angle(std::atan2(f_enu.y(), f_enu.x()) - yaw_ned_to_enu(std::atan2(f.y(), f.x()))), 0.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace cf::mavlink
