#include "cf/simulator/gimbal.hpp"

#include <algorithm>

namespace cf::sim {

Vec3 joint_angles(const Mat3& r) {
  const double tilt = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), tilt, std::atan2(r(1, 0), r(0, 0))};
}

Mat3 from_joint_angles(const Vec3& j) {
  return (Eigen::AngleAxisd(j.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(j.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(j.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

void GimbalModel::reset(const Quat& body) {
  r_ = body.toRotationMatrix();
  rate_ = Vec3::Zero();
  joints_ = Vec3::Zero();
}

void GimbalModel::step(double dt, const Vec3& rate_command, const Quat& body) {
  Vec3 cmd = rate_command;
  if (cmd.norm() > limits_.max_rate) cmd *= limits_.max_rate / cmd.norm();
  rate_ += (cmd - rate_) * std::min(1.0, dt / limits_.rate_time_constant);
  const double angle = rate_.norm() * dt;
  if (angle > 1e-12) r_ = Eigen::AngleAxisd(angle, rate_.normalized()).toRotationMatrix() * r_;
  // Re-orthonormalise against drift, then enforce the joint limits relative to the body.
  r_ = Quat(r_).normalized().toRotationMatrix();
  const Mat3 body_r = body.toRotationMatrix();
  // Of the two Euler solutions (tilt and pi - tilt), the joints follow the one nearer their last angles,
  // so a rate that drives the tilt past 90 deg meets the hard stop instead of flipping pan and roll.
  Vec3 j = joint_angles(body_r.transpose() * r_);
  const Vec3 alt(wrap_angle(j.x() + kPi), kPi - j.y(), wrap_angle(j.z() + kPi));
  auto distance = [&](const Vec3& c) {
    return std::abs(wrap_angle(c.x() - joints_.x())) + std::abs(c.y() - joints_.y()) +
           std::abs(wrap_angle(c.z() - joints_.z()));
  };
  if (distance(alt) < distance(j)) j = alt;
  const Vec3 clamped(std::clamp(j.x(), -limits_.roll_limit, limits_.roll_limit),
                     std::clamp(j.y(), limits_.tilt_min, limits_.tilt_max),
                     std::clamp(j.z(), -limits_.pan_limit, limits_.pan_limit));
  at_limit_ = !(clamped - j).isZero(1e-9);
  if (at_limit_) {
    r_ = body_r * from_joint_angles(clamped);
    j = clamped;
  }
  joints_ = j;
}

}  // namespace cf::sim
