#include "cf/simulator/gimbal_manager.hpp"

#include <algorithm>
#include <cmath>

#include "cf/common/mavlink/ned.hpp"

namespace cf::sim {

namespace mav = cf::mavlink;

namespace {

constexpr std::uint32_t kRollLock = 4;
constexpr std::uint32_t kPitchLock = 8;
constexpr std::uint32_t kYawLock = 16;
constexpr std::uint32_t kYawInVehicleFrame = 32;
constexpr double kPx4PitchRange = deg2rad(45.0);  // MNT_RANGE_PITCH 90: +-45
constexpr double kPx4RollRange = deg2rad(45.0);

const Mat3& flip() {
  static const Mat3 m = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return m;
}

// ZYX Euler angles (roll, pitch, yaw) of a rotation, and back.
Vec3 euler_of(const Mat3& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)), std::atan2(r(1, 0), r(0, 0))};
}
Mat3 from_euler(const Vec3& e) {
  return (Eigen::AngleAxisd(e.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(e.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(e.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

double heading_ned(const Quat& body) {
  const Vec3 forward = body * Vec3::UnitX();
  return mav::yaw_enu_to_ned(std::atan2(forward.y(), forward.x()));
}

bool finite_quat(const Quat& q) {
  return std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z()) &&
         q.norm() > 0.5;
}

}  // namespace

void SimGimbalManager::set_attitude(std::uint32_t flags, const Quat& q, const Vec3& rates, const Quat& body,
                                    double now) {
  (void)body;
  flags_ = flags;
  last_ = now;
  commanded_ = true;
  const bool has_q = finite_quat(q);
  euler_rates_ = all_finite(rates) ? rates : Vec3::Zero();
  if (dialect_ == mav::Autopilot::ArduPilot) {
    if (has_q && all_finite(rates)) return;  // ArduPilot takes angles or rates, never both
    yaw_locked_ = (flags & kYawLock) != 0;
    if (has_q) {
      euler_ = euler_of(q.normalized().toRotationMatrix());
      euler_rates_ = Vec3::Zero();
    }
    return;
  }
  if (has_q) euler_ = euler_of(q.normalized().toRotationMatrix());
}

std::optional<Mat3> SimGimbalManager::target(const Quat& body, double now) {
  if (!commanded_) return std::nullopt;
  euler_ += euler_rates_ * std::clamp(now - last_, 0.0, 0.1);
  last_ = now;
  if (dialect_ == mav::Autopilot::ArduPilot) {
    Vec3 e = euler_;
    if (!yaw_locked_) e.z() += heading_ned(body);
    return mav::attitude_ned_to_enu(Quat(from_euler(e))).toRotationMatrix();
  }
  euler_.x() = std::clamp(euler_.x(), -kPx4RollRange, kPx4RollRange);
  euler_.y() = std::clamp(euler_.y(), -kPx4PitchRange, kPx4PitchRange);
  euler_.z() = wrap_angle(euler_.z());
  return body.toRotationMatrix() * flip() * from_euler(euler_) * flip();
}

SimGimbalManager::Report SimGimbalManager::report(const Mat3& camera, const Quat& body) const {
  Report r;
  // Both report the angles their outputs drive the joints to: relative to the body on every axis.
  r.q = Quat(flip() * body.toRotationMatrix().transpose() * camera * flip());
  if (dialect_ == mav::Autopilot::ArduPilot) {
    r.flags = kRollLock | kPitchLock | kYawInVehicleFrame;  // what it says, whatever its servos do
  } else {
    r.flags = static_cast<std::uint16_t>(flags_ & (kRollLock | kPitchLock | kYawLock));
  }
  return r;
}

}  // namespace cf::sim
