#include "cf/simulator/targets.hpp"

#include <gtest/gtest.h>

namespace cf::sim {
namespace {

TEST(TargetModel, WaitsForItsEventThenMovesAtItsSpeedAlongTheRoute) {
  TargetSpec spec;
  spec.route = {{0, 0, 0}, {30, 0, 0}, {30, 40, 0}};
  spec.speed = 3.0;
  spec.start_event = "GO";
  spec.turn_radius = 0.0;  // on the point
  TargetModel t(spec);
  EXPECT_TRUE(t.position(50).isApprox(Vec3(0, 0, 0)));
  t.start(20.0);
  EXPECT_TRUE(t.position(30).isApprox(Vec3(30, 0, 0)));   // 30 m after 10 s
  EXPECT_TRUE(t.position(35).isApprox(Vec3(30, 15, 0)));  // round the corner
  EXPECT_TRUE(t.velocity(35).isApprox(Vec3(0, 3, 0)));
}

TEST(TargetModel, TurnsAtACornerOnItsTurnRadiusWithoutAJumpInItsVelocity) {
  // Arrange: 3 m/s, so a rider's turn radius of 3^2 / 2 = 4.5 m.
  TargetSpec spec;
  spec.route = {{0, 0, 0}, {30, 0, 0}, {30, 40, 0}};
  spec.speed = 3.0;
  TargetModel t(spec);
  t.start(0.0);
  // Act
  double nearest = 1e9, largest_step = 0.0;
  for (double time = 0.02; time < 20.0; time += 0.01) {  // it sets off at full speed: from then on
    nearest = std::min(nearest, (t.position(time) - Vec3(30, 0, 0)).norm());
    largest_step = std::max(largest_step, (t.velocity(time) - t.velocity(time - 0.01)).norm());
  }
  // Assert: inside the corner by 0.41 to 0.83 radii (where a circle of the radius and one of twice it
  // pass), and its velocity turning at most at its peak lateral acceleration, v^2 / R = 2 m/s^2.
  EXPECT_GT(nearest, 0.41 * 4.5);
  EXPECT_LT(nearest, 0.83 * 4.5);
  EXPECT_LT(largest_step, 2.0 * 0.01 * 1.05);
  EXPECT_TRUE(t.velocity(15.0).isApprox(Vec3(0, 3, 0), 1e-9));
}

TEST(TargetModel, IsHiddenOnlyWithinItsIntervalsCountedFromItsStart) {
  TargetSpec spec;
  spec.route = {{0, 0, 0}, {30, 0, 0}};
  spec.speed = 3.0;
  spec.start_event = "GO";
  spec.hidden = {{2.0, 1.0}, {6.0, 0.5}};
  TargetModel t(spec);
  EXPECT_FALSE(t.hidden(12.5));  // not started: its intervals have not begun
  t.start(10.0);
  EXPECT_FALSE(t.hidden(11.99));
  EXPECT_TRUE(t.hidden(12.0));
  EXPECT_TRUE(t.hidden(12.99));
  EXPECT_FALSE(t.hidden(13.0));
  EXPECT_TRUE(t.hidden(16.2));
  EXPECT_FALSE(t.hidden(16.5));
}

TEST(GpsDevice, FixesArriveAfterTheDelayAtTheRateWithTheirNoise) {
  GpsDevice dev(10.0, 0.1, 2.0, 0.1, 7);
  std::vector<GpsFix> got;
  for (double t = 0; t < 100.0; t += 0.01) {
    dev.sample(t, Vec3(1, 2, 3), Vec3(4, 0, 0));
    for (const auto& f : dev.deliver(t)) {
      EXPECT_GE(t - f.taken_at, 0.1 - 1e-9);
      EXPECT_LT(t - f.taken_at, 0.1 + 0.011);
      got.push_back(f);
    }
  }
  EXPECT_NEAR(static_cast<double>(got.size()), 1000.0, 2.0);
  double var = 0, speed_var = 0;
  for (const auto& f : got) {
    var += std::pow(f.position.x() - 1.0, 2);
    speed_var += std::pow(f.velocity.x() - 4.0, 2);
    EXPECT_EQ(f.velocity_sigma, 0.1);
  }
  EXPECT_NEAR(std::sqrt(var / static_cast<double>(got.size())), 2.0, 0.15);
  EXPECT_NEAR(std::sqrt(speed_var / static_cast<double>(got.size())), 0.1, 0.01);
}

}  // namespace
}  // namespace cf::sim
