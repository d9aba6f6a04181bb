#include "cf/common/shots/trailer_reference.hpp"

#include <algorithm>

namespace cf {

double trailer_length(const ShotSpec& shot) {
  constexpr double kShortest = 5.0;
  constexpr double kPerOffset = 0.5;
  const auto& p = shot.params;
  const double offset = std::max({std::abs(p.y_0), std::abs(p.x_s), std::abs(p.x_e), std::abs(p.r_0)});
  return std::max(kShortest, kPerOffset * offset);
}

void TrailerReference::reset(const RtFrame& rt) {
  heading_ = rt.heading;
  q_ = rt.origin.head<2>() - length_ * Vec2(std::cos(heading_), std::sin(heading_));
}

RtFrame TrailerReference::update(const Vec3& rt_position, const Vec3& rt_velocity, double dt) {
  const Vec2 p = rt_position.head<2>();
  const Vec2 v = rt_velocity.head<2>();
  Vec2 b = p - q_;
  b = b.norm() > 1e-9 ? Vec2(b.normalized()) : Vec2(std::cos(heading_), std::sin(heading_));
  // The trailer moves only along the bar, by the RT velocity's component along it (this keeps the bar's
  // length in continuous time). It is not snapped to the RT position: noise in the position would then
  // drag the trailer about and its heading would wander.
  q_ += v.dot(b) * b * dt;
  Vec2 bar = p - q_;
  if (bar.norm() < 1e-9) bar = b;
  bar.normalize();
  heading_ = std::atan2(bar.y(), bar.x());
  RtFrame f;
  f.origin = rt_position;
  f.velocity = rt_velocity;
  f.heading = heading_;
  f.heading_rate = (bar.x() * v.y() - bar.y() * v.x()) / length_;
  return f;
}

}  // namespace cf
