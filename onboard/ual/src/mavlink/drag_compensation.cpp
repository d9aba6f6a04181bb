#include "cf/ual/mavlink/drag_compensation.hpp"

#include <algorithm>

namespace cf::ual {

void DragCompensation::learn(const Vec3& target, const Vec3& target_velocity, const Vec3& target_acceleration,
                             const Vec3& position, double dt) {
  if (!s_.enabled || dt <= 0.0) return;
  const Vec2 way = target_velocity.head<2>();
  if (way.norm() < s_.min_speed || target_acceleration.head<2>().norm() > s_.max_acceleration) return;
  // An integral on the trail: more acceleration while the vehicle lags, less while it runs ahead.
  const double trail = (target - position).head<2>().dot(way.normalized());
  gain_ = std::clamp(gain_ + s_.learning_rate * trail * dt, 0.0, s_.max_gain);
}

Vec3 DragCompensation::feed_forward(const Vec3& reference_velocity) const {
  if (!s_.enabled) return Vec3::Zero();
  return {gain_ * reference_velocity.x(), gain_ * reference_velocity.y(), 0.0};
}

}  // namespace cf::ual
