#include "cf/simulator/gimbal.hpp"

#include <algorithm>

namespace cf::sim {
namespace {

// Damping of the least-squares joint solution, and how much dearer a roll motion is than pan or tilt.
constexpr double kDamping = 0.02;
constexpr double kRollWeight = 25.0;
constexpr int kIterations = 2;

Vec3 log_map(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

}  // namespace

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
  // Where the camera should be: its last inertial attitude turned by the rate (stabilisation included).
  Mat3 target = r_;
  const double angle = rate_.norm() * dt;
  if (angle > 1e-12) target = Eigen::AngleAxisd(angle, rate_.normalized()).toRotationMatrix() * r_;
  const Mat3 body_r = body.toRotationMatrix();
  const Vec3 lo(-limits_.roll_limit, limits_.tilt_min, -limits_.pan_limit);
  const Vec3 hi(limits_.roll_limit, limits_.tilt_max, limits_.pan_limit);
  const Eigen::DiagonalMatrix<double, 3> weight(kRollWeight, 1.0, 1.0);  // order: roll, tilt, pan
  Vec3 q = joints_;
  at_limit_ = false;
  for (int i = 0; i < kIterations; ++i) {
    // Joint axes in the body frame: pan about z, tilt about the panned y, roll about the tilted x.
    const Mat3 pan = Eigen::AngleAxisd(q.z(), Vec3::UnitZ()).toRotationMatrix();
    const Mat3 pan_tilt = pan * Eigen::AngleAxisd(q.y(), Vec3::UnitY()).toRotationMatrix();
    Mat3 jac;
    jac.col(0) = pan_tilt * Vec3::UnitX();
    jac.col(1) = pan * Vec3::UnitY();
    jac.col(2) = Vec3::UnitZ();
    const Vec3 error = body_r.transpose() * log_map(target * (body_r * from_joint_angles(q)).transpose());
    const Mat3 normal = jac.transpose() * jac + kDamping * kDamping * Mat3(weight);
    const Vec3 unclamped = q + normal.ldlt().solve(jac.transpose() * error);
    q = unclamped.cwiseMax(lo).cwiseMin(hi);
    if (!(q - unclamped).isZero(1e-12)) at_limit_ = true;
  }
  joints_ = q;
  r_ = body_r * from_joint_angles(q);
}

}  // namespace cf::sim
