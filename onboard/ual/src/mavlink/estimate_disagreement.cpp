#include "cf/ual/mavlink/estimate_disagreement.hpp"

#include <algorithm>
#include <cmath>

namespace cf::ual {

void EstimateDisagreement::add(double time, const Vec3& position, const Vec3& velocity) {
  if (!s_.enabled) return;
  const std::optional<Sample> before = last_;
  last_ = Sample{time, position, velocity};
  if (!before) return;
  const double dt = time - before->time;
  if (dt <= 0.0 || dt > s_.max_gap) return;
  // The velocity over the step taken as the mean of its ends (the estimator's is smooth between samples).
  const Vec3 gap = 0.5 * (before->velocity + velocity) * dt - (position - before->position);
  if (gap.norm() > s_.max_jump) return;
  const double keep = std::exp(-dt / s_.time_constant);
  displacement_gap_ = keep * displacement_gap_ + gap;
  weight_ = keep * weight_ + dt;
}

Vec3 EstimateDisagreement::velocity() const {
  // Until the average spans most of a time constant it is too short to tell a disagreement from noise.
  if (!s_.enabled || weight_ < 0.5 * s_.time_constant) return Vec3::Zero();
  const Vec3 v = displacement_gap_ / weight_;
  const double n = v.norm();
  if (n <= s_.dead_band) return Vec3::Zero();
  return v * ((std::min(n, s_.max_speed) - s_.dead_band) / n);
}

void EstimateDisagreement::reset() {
  last_.reset();
  displacement_gap_ = Vec3::Zero();
  weight_ = 0.0;
}

}  // namespace cf::ual
