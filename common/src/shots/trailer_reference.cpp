#include "cf/common/shots/trailer_reference.hpp"

#include <algorithm>
#include <utility>

namespace cf {

void TrailerReference::reset(const RtFrame& rt) {
  heading_ = rt.heading;
  q_ = rt.origin.head<2>() - length_ * Vec2(std::cos(heading_), std::sin(heading_));
}

RtFrame TrailerReference::update(const Vec3& rt_position, const Vec3& rt_velocity, double dt) {
  // The bar turns at the rate its tractor's velocity across it gives (the trailer's kinematics with the
  // bar's length kept), taken at the step's midpoint. The RT's position does not turn it: a GPS estimate's
  // noise, a fix's step or a jump along a rail would otherwise swing the bar, and the lever of an offset
  // (a lead 15 m ahead on a 7.5 m bar) doubles that swing at the drone.
  const Vec2 v = rt_velocity.head<2>();
  auto rate = [&](double heading) { return (std::cos(heading) * v.y() - std::sin(heading) * v.x()) / length_; };
  heading_ = wrap_angle(heading_ + dt * rate(heading_ + 0.5 * dt * rate(heading_)));
  const Vec2 bar(std::cos(heading_), std::sin(heading_));
  q_ = rt_position.head<2>() - length_ * bar;
  RtFrame f;
  f.origin = rt_position;
  f.velocity = rt_velocity;
  f.heading = heading_;
  f.heading_rate = rate(heading_);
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
