#pragma once
// The gimbal and the camera of a MAVLink drone, as the shot executor drives them (issue 18):
//  - gimbal (protocol v2): control taken once with DO_GIMBAL_MANAGER_CONFIGURE (cinefleet primary), then
//    the executor's inertial rates streamed as GIMBAL_MANAGER_SET_ATTITUDE angular velocities in the earth
//    frame (NED, yaw in earth frame), attitude left free (NaN); its state read from
//    GIMBAL_DEVICE_ATTITUDE_STATUS, the joints worked out against the body's attitude and the stops
//    given in the settings (the status has no "at the stop" flag).
//  - camera (camera protocol): video start/stop, zoom as a share of the lens's range, focus auto or at
//    infinity, each a command to the camera component; its state is what it accepted. ISO and white
//    balance have no MAVLink command (they are the camera's parameters) and are not sent.
// Pure logic, like MavlinkVehicle: frames in, frames out through the sink, the mission clock passed in.
#include <functional>
#include <optional>

#include "cf/common/geometry.hpp"
#include "cf/ual/mavlink/command_sender.hpp"

namespace cf::ual {

struct GimbalStops {
  double pan_limit = deg2rad(175.0);
  double tilt_min = deg2rad(-30.0);  // tilt positive down
  double tilt_max = deg2rad(100.0);
  double roll_limit = deg2rad(40.0);
  double margin = deg2rad(1.0);  // within this of a stop counts as at it
};

struct PayloadSettings {
  std::uint8_t system_id = 191;
  std::uint8_t component_id = mavlink::kCompIdOnboardComputer;
  std::uint8_t autopilot_system_id = 1;
  std::uint8_t autopilot_component_id = mavlink::kCompIdAutopilot1;  // the gimbal manager
  std::uint8_t gimbal_component_id = mavlink::kCompIdGimbal;         // the gimbal device
  std::uint8_t camera_component_id = mavlink::kCompIdCamera;
  double max_zoom = 8.0;  // the lens's longest focal length over its widest
  GimbalStops stops;
  CommandSettings commands;
};

struct GimbalReading {
  double stamp = 0.0;
  Quat camera = Quat::Identity();  // camera (x optical axis, y left, z up) to ENU
  Vec3 joints = Vec3::Zero();      // roll, tilt (positive down), pan relative to the body
  Vec3 rate = Vec3::Zero();        // inertial, ENU
  bool at_limit = false;
};

struct CameraRequest {
  bool recording = false;
  double zoom = 1.0;
  bool autofocus = true;
};

struct CameraReading {
  bool recording = false;
  double zoom = 1.0;
  bool autofocus = true;
  double recording_since = -1.0;
};

class MavlinkPayload {
 public:
  MavlinkPayload(const PayloadSettings& settings, mavlink::FrameSink sink);
  // `body`: the drone's attitude (body FLU to ENU) now. Returns the gimbal's state when the frame was one.
  std::optional<GimbalReading> on_frame(const mavlink::Frame& frame, const Quat& body, double now);
  void command_gimbal(const Vec3& rate_enu, double now);
  // Sends what differs from what the camera last accepted; `on_change` hears each acceptance.
  void command_camera(const CameraRequest& request, double now);
  void tick(double now);
  void on_camera_change(std::function<void(const CameraReading&)> f) { on_camera_change_ = std::move(f); }
  [[nodiscard]] const CameraReading& camera() const { return camera_; }
  [[nodiscard]] bool gimbal_controlled() const { return gimbal_configured_; }

 private:
  void send(const mavlink::Frame& f);
  void camera_command(std::uint16_t command, const std::array<float, 7>& params, double now,
                      const std::function<void(CameraReading&)>& apply);
  PayloadSettings s_;
  mavlink::FrameSink sink_;
  CommandSender commands_;
  bool gimbal_configure_sent_ = false;
  bool gimbal_configured_ = false;
  CameraReading camera_;
  std::optional<CameraRequest> asked_;  // the last request sent (nothing: none yet)
  std::function<void(const CameraReading&)> on_camera_change_;
};

// The joints (roll, tilt, pan) of a camera attitude relative to a body attitude, for a gimbal whose
// camera is Rz(pan) Ry(tilt) Rx(roll) from the body.
Vec3 gimbal_joints(const Quat& body, const Quat& camera);

}  // namespace cf::ual
