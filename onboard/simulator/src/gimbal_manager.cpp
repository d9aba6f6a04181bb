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

// ArduPilot's servo mount (AP_Mount_Servo): its servos at the earth-frame roll and pitch targets less the
// body's roll and pitch turned into the mount's yaw, a first-order lean correction; yaw relative to the body.
Vec3 servo_outputs(const Vec3& target, bool yaw_locked, const Vec3& body_euler) {
  const double yaw = yaw_locked ? wrap_angle(target.z() - body_euler.z()) : target.z();
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  return {target.x() - (body_euler.x() * c + body_euler.y() * s),
          target.y() - (-body_euler.x() * s + body_euler.y() * c), yaw};
}

bool finite_quat(const Quat& q) {
  return std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z()) && q.norm() > 0.5;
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
      euler_ = mav::euler_zyx(q.normalized().toRotationMatrix());
      euler_rates_ = Vec3::Zero();
    }
    return;
  }
  if (has_q) euler_ = mav::euler_zyx(q.normalized().toRotationMatrix());
}

std::optional<Mat3> SimGimbalManager::target(const Quat& body, double now) {
  if (!commanded_) return std::nullopt;
  euler_ += euler_rates_ * std::clamp(now - last_, 0.0, 0.1);
  last_ = now;
  if (dialect_ == mav::Autopilot::ArduPilot) {
    const Vec3 lean = mav::euler_zyx(mav::attitude_enu_to_ned(body).toRotationMatrix());
    return mav::camera_of(body, mav::from_euler_zyx(servo_outputs(euler_, yaw_locked_, lean)));
  }
  euler_.x() = std::clamp(euler_.x(), -kPx4RollRange, kPx4RollRange);
  euler_.y() = std::clamp(euler_.y(), -kPx4PitchRange, kPx4PitchRange);
  euler_.z() = wrap_angle(euler_.z());
  return mav::camera_of(body, mav::from_euler_zyx(euler_));
}

SimGimbalManager::Report SimGimbalManager::report(const Mat3& camera, const Quat& body) const {
  Report r;
  // Both report the angles their outputs drive the joints to: relative to the body on every axis.
  r.q = Quat(mav::relative_to_body(body, camera));
  if (dialect_ == mav::Autopilot::ArduPilot) {
    r.flags = kRollLock | kPitchLock | kYawInVehicleFrame;  // what it says, whatever its servos do
  } else {
    r.flags = static_cast<std::uint16_t>(flags_ & (kRollLock | kPitchLock | kYawLock));
  }
  return r;
}

}  // namespace cf::sim
