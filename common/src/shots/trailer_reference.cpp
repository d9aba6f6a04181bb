#include "cf/common/shots/trailer_reference.hpp"

#include <algorithm>
#include <utility>

namespace cf {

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

RtFrame TrailerReference::update(const RtFrame& rt, double dt) {
  RtFrame f = rt;
  const RtFrame towed = update(rt.origin, rt.velocity, dt);
  f.heading = towed.heading;
  f.heading_rate = towed.heading_rate;
  return f;
}

TowedTrajectory::TowedTrajectory(VirtualTrajectory rt, double bar_length, double from, std::optional<double> heading)
    : rt_(std::move(rt)), trailer_(bar_length), from_(from), heading_(heading) {
  restart();
}

void TowedTrajectory::restart() {
  tau_ = from_;
  frame_ = rt_.frame_at(from_);
  if (heading_) frame_.heading = *heading_;
  trailer_.reset(frame_);
}

RtFrame TowedTrajectory::at(double tau) {
  constexpr double kStep = 0.05;
  if (tau < tau_) restart();
  while (tau_ < tau - 1e-12) {
    const double dt = std::min(kStep, tau - tau_);
    tau_ += dt;
    const RtFrame raw = rt_.frame_at(tau_);
    frame_ = trailer_.update(raw, dt);
  }
  return frame_;
}

}  // namespace cf
