#include "cf/shot_executor/controllers.hpp"

#include <algorithm>

namespace cf::executor {

VelocityCommand DroneTrackingController::update(const Vec3& position, double yaw, const ShotReference& ref,
                                                double yaw_rate_ff, double dt) {
  const Vec3 e = ref.position - position;
  Vec3 v = ref.velocity + Vec3(g_.kp * e.x(), g_.kp * e.y(), g_.kp_z * e.z());
  const double h = v.head<2>().norm();
  if (h > g_.max_speed) v.head<2>() *= g_.max_speed / h;
  v.z() = std::clamp(v.z(), -g_.max_vertical_speed, g_.max_vertical_speed);
  const Vec3 dv = v - last_;
  const double max_dv = g_.max_acceleration * dt;
  if (dv.norm() > max_dv) v = last_ + dv * (max_dv / dv.norm());
  last_ = v;
  VelocityCommand cmd;
  cmd.velocity = v;
  cmd.yaw_rate = std::clamp(yaw_rate_ff + g_.kp_yaw * wrap_angle(ref.yaw - yaw), -g_.max_yaw_rate, g_.max_yaw_rate);
  return cmd;
}

Vec3 GimbalAttitudeController::update(const Mat3& current, const Mat3& desired, double dt, bool at_limit,
                                      double body_yaw) {
  // Feed-forward: the desired attitude's own angular velocity (a moving line of sight).
  Vec3 ff = Vec3::Zero();
  if (has_last_ && dt > 0) ff = skew_vee(desired * last_desired_.transpose()) / dt;
  last_desired_ = desired;
  has_last_ = true;
  // Error rotation in the inertial frame as angle * axis (the log map). The skew-symmetric part alone,
  // sin(angle) * axis, vanishes near 180 deg: a camera facing away from its target would never turn.
  const Eigen::AngleAxisd err(Mat3(current * desired.transpose()));
  const Vec3 e = err.angle() * err.axis();
  Vec3 w = ff - g_.kp * e - g_.ki * integral_;
  const bool saturated = w.norm() > g_.max_rate;
  if (saturated) w *= g_.max_rate / w.norm();
  if (!saturated && !at_limit) {
    integral_ += e * dt;
    if (integral_.norm() > g_.integral_limit) integral_ *= g_.integral_limit / integral_.norm();
  }
  if (at_limit) {
    // Headings relative to the body lie in (-pi, pi]; their difference is the turn in front of the body.
    // When it is not the shortest turn, the shortest one crosses the stop behind the body.
    const Vec3 cx = current.col(0), dx = desired.col(0);
    if (cx.head<2>().norm() > 0.1 && dx.head<2>().norm() > 0.1) {
      const double cur = wrap_angle(std::atan2(cx.y(), cx.x()) - body_yaw);
      const double want = wrap_angle(std::atan2(dx.y(), dx.x()) - body_yaw);
      const double through_front = want - cur;
      if (std::abs(through_front) > kPi) {
        w.z() = std::clamp(g_.kp * through_front, -g_.max_rate, g_.max_rate);
        integral_.z() = 0.0;
      }
    }
  }
  return w;
}

}  // namespace cf::executor
