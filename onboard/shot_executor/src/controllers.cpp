#include "cf/shot_executor/controllers.hpp"

#include <algorithm>

namespace cf::executor {

namespace {
// s: the time constant of the reference acceleration's filter.
constexpr double kReferenceAccelerationFilter = 0.1;
}  // namespace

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
  // The reference's acceleration: its velocity's change, through a first-order filter (a rail's corner,
  // sampled, is a step), within what the drone can do.
  if (last_ref_velocity_ && dt > 0) {
    const Vec3 raw = (ref.velocity - *last_ref_velocity_) / dt;
    ref_acceleration_ += (raw - ref_acceleration_) * std::min(1.0, dt / kReferenceAccelerationFilter);
    if (ref_acceleration_.norm() > g_.max_acceleration) ref_acceleration_ *= g_.max_acceleration / ref_acceleration_.norm();
  }
  last_ref_velocity_ = ref.velocity;
  cmd.reference = TrajectoryPoint{ref.position, ref.velocity, ref_acceleration_};
  return cmd;
}

Mat3 GimbalAttitudeController::setpoint(const Mat3& current, const Mat3& desired, double body_yaw) {
  // Far from the desired attitude the geodesic on SO(3) rolls the camera, and from near the nadir it can
  // need more roll than the stop allows: pinned there, the error never shrinks. So the setpoint walks
  // from the current pan and tilt towards the desired ones with the horizon level, at most
  // shaping_step ahead; the pan turns through the front of the body, never across the stop behind it.
  const PanTilt c = pan_tilt_of(current), d = pan_tilt_of(desired);
  const double d_pan = wrap_angle(d.pan - body_yaw) - wrap_angle(c.pan - body_yaw);
  const double d_tilt = d.tilt - c.tilt;
  const double span = std::max(std::abs(d_pan), std::abs(d_tilt));
  shaping_ = span > g_.shaping_step;
  if (!shaping_) return desired;
  const double k = g_.shaping_step / span;
  return pan_tilt_rotation({c.pan + k * d_pan, c.tilt + k * d_tilt});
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
  target_ = setpoint(current, desired, body_yaw);
  const Eigen::AngleAxisd err(Mat3(current * target_.transpose()));
  const Vec3 e = err.angle() * err.axis();
  Vec3 w = ff - g_.kp * e - g_.ki * integral_;
  const bool saturated = w.norm() > g_.max_rate;
  if (saturated) w *= g_.max_rate / w.norm();
  if (!saturated && !at_limit && !shaping_) {
    integral_ += e * dt;
    if (integral_.norm() > g_.integral_limit) integral_ *= g_.integral_limit / integral_.norm();
  }
  return w;
}

}  // namespace cf::executor
