#pragma once
// A 3-axis stabilised gimbal (pan, tilt, roll joints in that order from the drone body) driven by
// angular-rate commands in the inertial frame, as the paper's BaseCam controller: the camera keeps its
// inertial attitude while the body moves, until a joint reaches its stop.
//
// The joints are the state, as on the real mechanism: each step solves for the joint motion that best
// gives the commanded inertial rotation (damped, weighted least squares). Near the tilt's gimbal lock
// (optical axis along the pan axis) pan and roll turn about the same axis; the weights give that motion
// to the pan, so the roll does not wander onto its stop.
#include "cf/common/geometry.hpp"

namespace cf::sim {

struct GimbalLimits {
  double rate_time_constant = 0.04;
  double max_rate = 3.0;              // rad/s
  double pan_limit = deg2rad(175.0);  // |pan| relative to the body
  double tilt_min = deg2rad(-30.0);   // tilt is positive down
  double tilt_max = deg2rad(100.0);
  double roll_limit = deg2rad(40.0);
};

class GimbalModel {
 public:
  explicit GimbalModel(const GimbalLimits& limits) : limits_(limits) {}
  void step(double dt, const Vec3& rate_command, const Quat& body);

  [[nodiscard]] const Mat3& camera() const { return r_; }  // camera (x optical axis, y left, z up) to ENU
  [[nodiscard]] Vec3 joints() const { return joints_; }    // roll, tilt, pan relative to the body
  [[nodiscard]] const Vec3& rate() const { return rate_; }
  [[nodiscard]] bool at_limit() const { return at_limit_; }
  void reset(const Quat& body);

 private:
  GimbalLimits limits_;
  Mat3 r_ = Mat3::Identity();
  Vec3 rate_ = Vec3::Zero();
  Vec3 joints_ = Vec3::Zero();
  bool at_limit_ = false;
};

// R = Rz(pan) Ry(tilt) Rx(roll) of joints (roll, tilt, pan).
Mat3 from_joint_angles(const Vec3& joints);

}  // namespace cf::sim
