#pragma once
// A simulated autopilot's gimbal manager: how it takes GIMBAL_MANAGER_SET_ATTITUDE and how it reports
// its gimbal (GIMBAL_DEVICE_ATTITUDE_STATUS, from the autopilot's own component), as each autopilot's
// firmware does for a gimbal on its outputs:
//  - ArduPilot's mount library (a servo mount, MNT1_TYPE 1): q as Euler angles, roll and pitch in the
//    earth frame, yaw in the earth frame with YAW_LOCK and relative to the vehicle without; q NaN: the
//    angular velocities as Euler rates, yaw in the earth frame with YAW_LOCK. The servos go to the
//    roll and pitch targets less the body's roll and pitch turned into the mount's yaw (its first-order
//    lean correction: degrees off when the body leans and the camera looks down and aside). Reported: the
//    servos' angles, relative to the body on every axis, under flags that say roll and pitch locked and
//    yaw in the vehicle frame.
//  - PX4's gimbal on its outputs (MNT_MODE_OUT 0, MNT_DO_STAB 0): q as Euler angles applied as joint
//    positions relative to the body whatever the lock flags (they mark an axis absolute, which only a
//    stabilised mount compensates), the angular velocities added to them; pitch within +-45 degrees
//    (MNT_RANGE_PITCH 90). Reported relative to the body, the command's lock flags echoed.
// Pure logic: quaternions in MAVLink's frames (FRD to NED), the camera in cinefleet's (FLU to ENU).
#include <cstdint>
#include <optional>

#include "cf/common/geometry.hpp"
#include "cf/common/mavlink/autopilot_modes.hpp"

namespace cf::sim {

class SimGimbalManager {
 public:
  explicit SimGimbalManager(mavlink::Autopilot dialect) : dialect_(dialect) {}
  // A GIMBAL_MANAGER_SET_ATTITUDE: its flags, q (NaN: none), angular velocities (NaN: none); the body
  // attitude (FLU to ENU) when it came.
  void set_attitude(std::uint32_t flags, const Quat& q, const Vec3& rates, const Quat& body, double now);
  // The camera attitude (FLU to ENU) it steers the gimbal to now; nothing before any command.
  [[nodiscard]] std::optional<Mat3> target(const Quat& body, double now);
  struct Report {
    Quat q = Quat::Identity();  // FRD to NED, yaw per the flags
    std::uint16_t flags = 0;
  };
  [[nodiscard]] Report report(const Mat3& camera, const Quat& body) const;

 private:
  mavlink::Autopilot dialect_;
  bool commanded_ = false;
  Vec3 euler_ = Vec3::Zero();  // roll, pitch, yaw (NED): ArduPilot's earth-frame roll and pitch, PX4's joints
  Vec3 euler_rates_ = Vec3::Zero();
  bool yaw_locked_ = false;  // ArduPilot: the yaw in the earth frame
  std::uint32_t flags_ = 0;
  double last_ = 0.0;
};

}  // namespace cf::sim
