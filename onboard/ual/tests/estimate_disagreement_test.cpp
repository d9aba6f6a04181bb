// The disagreement of an autopilot's velocity estimate with its position's change, with numbers worked by
// hand, and what feeding it forward does to a proportional position loop.
#include "cf/ual/mavlink/estimate_disagreement.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cf::ual {
namespace {

constexpr double kDt = 0.02;  // 50 Hz, as the layer asks LOCAL_POSITION_NED

// The autopilot's clock as LOCAL_POSITION_NED stamps it: whole milliseconds.
double stamp(int i) {
  return std::floor(i * kDt * 1000.0) / 1000.0;
}

TEST(EstimateDisagreement, IsTheVelocityTheEstimateHasBeyondItsPositionsChange) {
  // Arrange: an estimate moving 3 m/s east by its position while its velocity says 3.3 m/s east and
  // 0.2 m/s down.
  EstimateDisagreement d(EstimateDisagreementSettings{});
  // Act: 3 s of samples.
  for (int i = 0; i <= 150; ++i) d.add(stamp(i), Vec3(0.0, 3.0 * stamp(i), 10.0), Vec3(0.0, 3.3, 0.2));
  // Assert: 0.3 m/s and 0.2 m/s (0.361 long), within what millisecond stamps blur, less the dead band
  // along it: 0.311 long, 0.259 and 0.172.
  EXPECT_NEAR(d.velocity().x(), 0.0, 1e-9);
  EXPECT_NEAR(d.velocity().y(), 0.259, 0.01);
  EXPECT_NEAR(d.velocity().z(), 0.172, 0.01);
}

TEST(EstimateDisagreement, IsNothingForAnEstimateThatAgreesWithItself) {
  // Arrange: a vehicle speeding up at 2 m/s^2 from rest, its position the integral of its velocity.
  EstimateDisagreement d(EstimateDisagreementSettings{});
  // Act
  for (int i = 0; i <= 150; ++i) {
    const double t = stamp(i);
    d.add(t, Vec3(t * t, 0.0, 0.0), Vec3(2.0 * t, 0.0, 0.0));
  }
  // Assert: the mean of a step's end velocities is exact for a constant acceleration.
  EXPECT_LT(d.velocity().norm(), 1e-9);
}

TEST(EstimateDisagreement, LeavesOutAResetsJumpAndSaysNothingBeforeHalfATimeConstant) {
  // Arrange
  EstimateDisagreement d(EstimateDisagreementSettings{});
  const Vec3 still = Vec3::Zero(), drifting(0.4, 0.0, 0.0);
  // Act, Assert: 0.4 s of a velocity of 0.4 m/s at a still position: too short to tell.
  for (int i = 0; i <= 20; ++i) d.add(stamp(i), still, drifting);
  EXPECT_EQ(d.velocity(), Vec3::Zero());
  // Then the estimator's reset moves its position 2 m in one step: that step is left out.
  for (int i = 21; i <= 100; ++i) d.add(stamp(i), i > 50 ? Vec3(2.0, 0.0, 0.0) : still, drifting);
  EXPECT_NEAR(d.velocity().x(), 0.35, 1e-6);  // 0.4 less the 0.05 dead band
  // A longer disagreement than max_speed is sent as max_speed less the dead band, in its direction.
  EstimateDisagreement big(EstimateDisagreementSettings{});
  for (int i = 0; i <= 100; ++i) big.add(stamp(i), still, Vec3(3.0, 4.0, 0.0));
  EXPECT_NEAR(big.velocity().x(), 0.57, 1e-6);
  EXPECT_NEAR(big.velocity().y(), 0.76, 1e-6);
  // One within the dead band is none.
  EstimateDisagreement small(EstimateDisagreementSettings{});
  for (int i = 0; i <= 100; ++i) small.add(stamp(i), still, Vec3(0.04, 0.0, 0.0));
  EXPECT_EQ(small.velocity(), Vec3::Zero());
}

TEST(EstimateDisagreement, FedForwardItBringsAProportionalLoopsHoverOntoItsTarget) {
  // Arrange: an autopilot's position loop, gain 0.95 /s (PX4's MPC_XY_P), whose velocity loop reaches
  // its estimated velocity; its estimator's velocity is 0.4 m/s more than its position moves. Without
  // the feed-forward it hovers 0.4 / 0.95 = 0.42 m short of its target; with it, only the dead band's
  // 0.05 / 0.95 = 0.053 m.
  constexpr double kGain = 0.95, kBias = 0.4, kTarget = 5.0;
  auto hover = [&](bool fed_forward) {
    EstimateDisagreement d(EstimateDisagreementSettings{});
    double position = 0.0;
    for (int i = 0; i <= 1500; ++i) {  // 30 s
      const double feed = fed_forward ? d.velocity().x() : 0.0;
      const double estimated_velocity = feed + kGain * (kTarget - position);
      d.add(stamp(i), Vec3(position, 0, 0), Vec3(estimated_velocity, 0, 0));
      position += (estimated_velocity - kBias) * kDt;
    }
    return kTarget - position;
  };
  // Act
  const double without = hover(false), with = hover(true);
  // Assert
  EXPECT_NEAR(without, kBias / kGain, 0.01);
  EXPECT_NEAR(with, 0.05 / kGain, 0.01);
}

TEST(EstimateDisagreement, IsNothingWhenOff) {
  EstimateDisagreementSettings off;
  off.enabled = false;
  EstimateDisagreement d(off);
  for (int i = 0; i <= 100; ++i) d.add(stamp(i), Vec3::Zero(), Vec3(0.4, 0.0, 0.0));
  EXPECT_EQ(d.velocity(), Vec3::Zero());
}

}  // namespace
}  // namespace cf::ual
