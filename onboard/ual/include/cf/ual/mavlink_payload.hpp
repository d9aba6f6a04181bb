#pragma once
// The gimbal and the camera of a MAVLink drone, as the shot executor drives them:
//  - gimbal (protocol v2): control taken once with DO_GIMBAL_MANAGER_CONFIGURE (cinefleet primary), then
//    the attitude the executor steers the camera to, as GIMBAL_MANAGER_SET_ATTITUDE angles (rates left
//    free: ArduPilot takes angles or rates, not both), in the frame the autopilot's gimbal manager uses
//    for that gimbal: the earth frame on every axis (ROLL/PITCH/YAW_LOCK, yaw in the earth frame) for
//    ArduPilot's mount library and for a MAVLink gimbal device; relative to the body on every axis for
//    PX4's own gimbal on its outputs (its AUX mode applies the angles as joint positions unless
//    MNT_DO_STAB stabilises them). Its state is read from GIMBAL_DEVICE_ATTITUDE_STATUS: a gimbal
//    device's own (154), with its flags (yaw relative to the vehicle or to north, roll and pitch to the
//    horizon), before the autopilot's; the autopilot's own report of a gimbal on its outputs (PX4's,
//    ArduPilot's servo mount) is the joints' angles, relative to the body on every axis (ArduPilot's flags
//    say roll and pitch are earth-frame, but a servo mount reports its servos' angles), and ArduPilot's
//    servo mount is asked for angles that its first-order lean correction turns into the joints that
//    point the camera. The joints are worked out against the body's attitude,
//    "at a stop" from the gimbal manager's limits (GIMBAL_MANAGER_INFORMATION) or the configured ones.
//  - camera (camera protocol): video start/stop, zoom as a share of the lens's range, focus auto or at
//    infinity, each a command to the camera component; its state is what it accepted. A camera that
//    refuses a command, or never answers, is a problem said in its state ("not recorded: ..."). ISO and
//    white balance have no MAVLink command (they are the camera's parameters) and are not sent.
// Pure logic, like MavlinkVehicle: frames in, frames out through the sink, the mission clock passed in.
#include <functional>
#include <optional>
#include <string>

#include "cf/common/geometry.hpp"
#include "cf/common/mavlink/autopilot_modes.hpp"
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
  std::optional<std::uint8_t> autopilot_system_id;                   // nothing until the vehicle layer has found it
  std::uint8_t autopilot_component_id = mavlink::kCompIdAutopilot1;  // the gimbal manager
  std::optional<std::uint8_t> gimbal_component_id;  // who reports the gimbal's state; nothing: any of its system's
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
  std::string problem;  // the camera refused or did not answer ("not recorded: ..."); empty: none known
};

class MavlinkPayload {
 public:
  MavlinkPayload(const PayloadSettings& settings, mavlink::FrameSink sink);
  void set_autopilot(std::uint8_t system, std::optional<mavlink::Autopilot> autopilot);
  // `body`: the drone's attitude (body FLU to ENU) now. Returns the gimbal's state when the frame was one.
  std::optional<GimbalReading> on_frame(const mavlink::Frame& frame, const Quat& body, double now);
  // The camera attitude (camera frame to ENU) to point at; `body` the drone's attitude now.
  void command_gimbal(const Quat& camera, const Quat& body, double now);
  // Sends what differs from what the camera last accepted; `on_change` hears each acceptance and problem.
  void command_camera(const CameraRequest& request, double now);
  void tick(double now);
  void on_camera_change(std::function<void(const CameraReading&)> f) { on_camera_change_ = std::move(f); }
  [[nodiscard]] const CameraReading& camera() const { return camera_; }
  [[nodiscard]] bool gimbal_controlled() const { return gimbal_configured_; }
  [[nodiscard]] const GimbalStops& stops() const { return s_.stops; }

 private:
  void send(const mavlink::Frame& f);
  void take_gimbal(double now);
  void on_gimbal_information(const mavlink::Message& m);
  [[nodiscard]] std::optional<GimbalReading> gimbal_reading(const mavlink::Message& m, const Quat& body, double now);
  // Whether the gimbal's state is the autopilot's own report (a gimbal on its outputs), and how that
  // report reads and the gimbal is commanded: with the report's flags and earth-frame angles (a gimbal
  // device, a self-stabilised mount); PX4's outputs, joints relative to the body both ways (unless
  // MNT_DO_STAB stabilises them); ArduPilot's servo mount (MNT1_TYPE 1, asked with PARAM_REQUEST_READ),
  // reported as its servos' angles and asked for angles its lean correction turns into the joints wanted.
  [[nodiscard]] bool reported_by_autopilot() const;
  enum class GimbalDrive { Flagged, Px4Outputs, ServoMount };
  [[nodiscard]] GimbalDrive gimbal_drive() const;
  void ask_mount_type(double now);
  void on_param_value(const mavlink::Message& m);
  void camera_command(std::uint16_t command, const std::array<float, 7>& params, double now,
                      const std::function<void(CameraReading&)>& apply);
  void camera_problem(const std::string& problem);
  PayloadSettings s_;
  mavlink::FrameSink sink_;
  CommandSender commands_;
  std::optional<mavlink::Autopilot> autopilot_;
  bool gimbal_configure_sent_ = false;
  bool gimbal_configured_ = false;
  std::optional<std::uint8_t> gimbal_reporter_;  // the component its state came from
  std::optional<int> mount_type_;                // ArduPilot's MNT1_TYPE, once it answered
  double mount_type_asked_ = -1e9;
  std::optional<GimbalReading> last_gimbal_;
  CameraReading camera_;
  std::optional<CameraRequest> asked_;  // the last request sent (nothing: none yet)
  bool asked_before_ = false;
  std::function<void(const CameraReading&)> on_camera_change_;
};

// The joints (roll, tilt, pan) of a camera attitude relative to a body attitude, for a gimbal whose
// camera is Rz(pan) Ry(tilt) Rx(roll) from the body.
Vec3 gimbal_joints(const Quat& body, const Quat& camera);

}  // namespace cf::ual
