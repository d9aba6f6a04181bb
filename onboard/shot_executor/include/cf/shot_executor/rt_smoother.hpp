#pragma once
// Smooths the position of an RT that follows a real target: a critically damped second-order tracking
// filter driven by the estimate's position, with the estimate's velocity as feed-forward (so a target
// at constant velocity is followed without lag). Each new GPS fix moves the estimate by a step; through
// this filter the reference's acceleration stays bounded and the drone's jerk low.
#include "cf/common/geometry.hpp"

namespace cf::executor {

class RtSmoother {
 public:
  explicit RtSmoother(double bandwidth) : wn_(bandwidth) {}
  void reset(const Vec3& position, const Vec3& velocity) {
    x_ = position;
    v_ = velocity;
  }
  // Returns the smoothed position; velocity() is its rate.
  const Vec3& update(const Vec3& position, const Vec3& velocity, double dt) {
    const Vec3 a = wn_ * wn_ * (position - x_) + 2.0 * wn_ * (velocity - v_);
    v_ += a * dt;
    x_ += v_ * dt;
    return x_;
  }
  [[nodiscard]] const Vec3& position() const { return x_; }
  [[nodiscard]] const Vec3& velocity() const { return v_; }

 private:
  double wn_;
  Vec3 x_ = Vec3::Zero();
  Vec3 v_ = Vec3::Zero();
};

}  // namespace cf::executor
