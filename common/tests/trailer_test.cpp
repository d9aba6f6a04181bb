#include <gtest/gtest.h>

#include <random>

#include "cf/common/shots/trailer_reference.hpp"

namespace cf {
namespace {

constexpr double kDt = 0.02;

TEST(TrailerReference, StraightMotionKeepsTheHeadingExactly) {
  TrailerReference t(5.0);
  t.reset({Vec3(0, 0, 0), Vec3(2, 2, 0), kPi / 4});
  RtFrame f;
  for (int i = 1; i <= 500; ++i) f = t.update(Vec3(i * kDt * 2, i * kDt * 2, 0), Vec3(2, 2, 0), kDt);
  EXPECT_NEAR(f.heading, kPi / 4, 1e-9);
  EXPECT_NEAR(f.heading_rate, 0.0, 1e-9);
}

TEST(TrailerReference, RightAngleTurnIsSmoothedOverAboutABarLength) {
  // Arrange: east at 2 m/s for 20 m, then north; bar 5 m.
  TrailerReference t(5.0);
  t.reset({Vec3(0, 0, 0), Vec3(2, 0, 0), 0.0});
  double max_step = 0.0, prev = 0.0, heading_after_5m = 0, heading_after_20m = 0;
  // Act
  for (int i = 1; i <= 1000; ++i) {
    const double s = i * kDt * 2.0;
    const Vec3 p = s <= 20 ? Vec3(s, 0, 0) : Vec3(20, s - 20, 0);
    const Vec3 v = s <= 20 ? Vec3(2, 0, 0) : Vec3(0, 2, 0);
    const RtFrame f = t.update(p, v, kDt);
    max_step = std::max(max_step, std::abs(wrap_angle(f.heading - prev)));
    prev = f.heading;
    if (std::abs(s - 25) < 1e-9) heading_after_5m = f.heading;
    if (std::abs(s - 40) < 1e-9) heading_after_20m = f.heading;
  }
  // Assert: no jump, and the tractrix law for the heading error: tan(err/2) = tan(45 deg) * exp(-s/L):
  // one bar length after the corner err = 40.4 deg (heading 49.6), four bar lengths err = 2.1 deg.
  EXPECT_LT(max_step, deg2rad(2.0));
  EXPECT_NEAR(heading_after_5m, kPi / 2 - 2 * std::atan(std::exp(-1.0)), deg2rad(1.0));
  EXPECT_NEAR(heading_after_20m, kPi / 2 - 2 * std::atan(std::exp(-4.0)), deg2rad(0.3));
}

TEST(TrailerReference, HeadingFreezesWhenTheRtStops) {
  TrailerReference t(5.0);
  t.reset({Vec3(0, 0, 0), Vec3(0, 1, 0), kPi / 2});
  RtFrame f;
  for (int i = 1; i <= 100; ++i) f = t.update(Vec3(0, i * kDt, 0), Vec3(0, 1, 0), kDt);
  const double before = f.heading;
  for (int i = 0; i < 500; ++i) f = t.update(Vec3(0, 2.0, 0), Vec3::Zero(), kDt);
  EXPECT_NEAR(f.heading, before, 1e-12);
}

TEST(TrailerReference, PositionNoiseDoesNotTurnTheBarAndVelocityNoiseTurnsItLittle) {
  // Arrange: RT east at 3 m/s, position noise 1.5 m at 50 Hz; velocity clean, then with the noise of a
  // receiver's Doppler velocity (0.1 m/s per axis).
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1.0);
  TrailerReference clean(8.0), doppler(8.0);
  clean.reset({Vec3(0, 0, 0), Vec3(3, 0, 0), 0.0});
  doppler.reset({Vec3(0, 0, 0), Vec3(3, 0, 0), 0.0});
  double clean_max = 0, doppler_sq = 0;
  int count = 0;
  // Act
  for (int i = 1; i <= 2000; ++i) {
    const Vec3 p(3 * i * kDt + 1.5 * n(rng), 1.5 * n(rng), 0);
    clean_max = std::max(clean_max, std::abs(clean.update(p, Vec3(3, 0, 0), kDt).heading));
    const double h = doppler.update(p, Vec3(3 + 0.1 * n(rng), 0.1 * n(rng), 0), kDt).heading;
    doppler_sq += h * h;
    ++count;
  }
  // Assert: the position's noise leaves the bar still; the velocity's, white at 50 Hz, is averaged over
  // the bar's time constant L / v = 2.7 s: 0.1 / 3 rad * sqrt(0.02 / (2 * 2.7)) = 0.12 deg.
  EXPECT_LT(clean_max, 1e-12);
  EXPECT_LT(std::sqrt(doppler_sq / count), deg2rad(0.3));
}

}  // namespace
}  // namespace cf
