#include "cf/ual/mavlink_payload.hpp"

#include <cmath>
#include <limits>

#include "cf/common/log.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/common/mavlink/message_table.hpp"
#include "cf/common/mavlink/ned.hpp"
#include "cf/common/mavlink/payload.hpp"

namespace cf::ual {

namespace mav = cf::mavlink;
using mav::CommandResult;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr std::uint32_t kGimbalManagerInformation = 280;
constexpr std::uint32_t kGimbalDeviceAttitudeStatus = 285;
constexpr std::uint32_t kCommandAck = 77;
constexpr std::uint32_t kParamValue = 22;
constexpr double kParamRetry = 2.0;
constexpr const char* kMountTypeParam = "MNT1_TYPE";  // s between asks of an unanswered parameter
constexpr std::uint16_t kCmdRequestMessage = 512;
// GIMBAL_MANAGER_FLAGS and GIMBAL_DEVICE_FLAGS (the same bits in both).
constexpr std::uint32_t kRollLock = 4;
constexpr std::uint32_t kPitchLock = 8;
constexpr std::uint32_t kYawLock = 16;
constexpr std::uint32_t kYawInVehicleFrame = 32;
constexpr std::uint32_t kYawInEarthFrame = 64;

// ArduPilot's servo mount drives its servos to the earth-frame roll and pitch asked less the body's roll
// and pitch turned into the mount's yaw, a first-order lean correction that leaves the camera degrees off
// when the body leans and the camera looks down and aside: it is asked for what comes out as the joints
// that point the camera (the yaw relative to the body).
Mat3 servo_mount_target(const Quat& body, const Quat& camera) {
  const Vec3 joints = mav::euler_zyx(mav::relative_to_body(body, camera.toRotationMatrix()));
  const Vec3 lean = mav::euler_zyx(mav::attitude_enu_to_ned(body).toRotationMatrix());
  const double c = std::cos(joints.z());
  const double s = std::sin(joints.z());
  return mav::from_euler_zyx(
      {joints.x() + lean.x() * c + lean.y() * s, joints.y() - lean.x() * s + lean.y() * c, joints.z()});
}

double heading_ned(const Quat& body) {
  const Vec3 forward = body * Vec3::UnitX();
  return mav::yaw_enu_to_ned(std::atan2(forward.y(), forward.x()));
}

bool at_a_stop(const Vec3& joints, const GimbalStops& s) {
  return std::abs(joints.x()) >= s.roll_limit - s.margin || joints.y() <= s.tilt_min + s.margin ||
         joints.y() >= s.tilt_max - s.margin || std::abs(joints.z()) >= s.pan_limit - s.margin;
}

// A limit pair the gimbal manager gave, when it is one (PX4 leaves the roll's unset).
bool sane(double lo, double hi) {
  return std::isfinite(lo) && std::isfinite(hi) && lo < hi && std::abs(lo) <= 2 * kPi && std::abs(hi) <= 2 * kPi &&
         hi - lo > deg2rad(1.0);
}

}  // namespace

Vec3 gimbal_joints(const Quat& body, const Quat& camera) {
  const Mat3 r = (body.conjugate() * camera).normalized().toRotationMatrix();
  const double pan = std::atan2(r(1, 0), r(0, 0));
  const double tilt = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  return {roll, tilt, pan};
}

MavlinkPayload::MavlinkPayload(const PayloadSettings& settings, mav::FrameSink sink)
    : s_(settings),
      sink_(std::move(sink)),
      commands_(aimed_at(settings.commands, settings.autopilot_system_id.value_or(1), settings.autopilot_component_id),
                [this](const mav::Frame& f) { send(f); }) {}

void MavlinkPayload::set_autopilot(std::uint8_t system, std::optional<mav::Autopilot> autopilot) {
  s_.autopilot_system_id = system;
  commands_.set_target_system(system);
  autopilot_ = autopilot;
}

void MavlinkPayload::send(const mav::Frame& f) {
  mav::Frame out = f;
  out.system_id = s_.system_id;
  out.component_id = s_.component_id;
  sink_(out);
}

bool MavlinkPayload::reported_by_autopilot() const {
  return gimbal_reporter_.value_or(s_.autopilot_component_id) == s_.autopilot_component_id;
}

MavlinkPayload::GimbalDrive MavlinkPayload::gimbal_drive() const {
  if (!reported_by_autopilot()) return GimbalDrive::Flagged;
  if (autopilot_ == mav::Autopilot::Px4) return GimbalDrive::Px4Outputs;
  if (autopilot_ == mav::Autopilot::ArduPilot && mount_type_ == mav::kMountTypeServo) return GimbalDrive::ServoMount;
  return GimbalDrive::Flagged;
}

void MavlinkPayload::ask_mount_type(double now) {
  if (mount_type_ || autopilot_ != mav::Autopilot::ArduPilot || now - mount_type_asked_ < kParamRetry) return;
  mount_type_asked_ = now;
  const auto* info = mav::find_message("PARAM_REQUEST_READ");
  mav::PayloadWriter w(*info);
  if (!w.set("param_index", -1) || !w.set("target_system", *s_.autopilot_system_id) ||
      !w.set("target_component", s_.autopilot_component_id) || !w.set_text("param_id", kMountTypeParam))
    return;
  mav::Frame f;
  f.message_id = info->id;
  f.payload = w.bytes();
  send(f);
}

void MavlinkPayload::on_param_value(const mav::Message& m) {
  if (m.text("param_id") != kMountTypeParam) return;
  mount_type_ = static_cast<int>(std::lround(m.get("param_value")));
  spdlog::info("the autopilot's mount is of type {}{}", *mount_type_,
               *mount_type_ == mav::kMountTypeServo
                   ? " (servos: its report is their angles; asked so they come out at the camera's joints)"
                   : " (its report read with its flags)");
}

std::optional<GimbalReading> MavlinkPayload::on_frame(const mav::Frame& frame, const Quat& body, double now) {
  if (!s_.autopilot_system_id || frame.system_id != *s_.autopilot_system_id) return std::nullopt;
  const mav::Message m(frame);
  if (m.id() == kCommandAck) {
    const auto to = static_cast<std::uint8_t>(m.get("target_system"));
    if (to == 0 || to == s_.system_id) commands_.on_ack(m, now);
    return std::nullopt;
  }
  if (frame.component_id == s_.autopilot_component_id && m.id() == kGimbalManagerInformation) {
    on_gimbal_information(m);
    return std::nullopt;
  }
  if (frame.component_id == s_.autopilot_component_id && m.id() == kParamValue) {
    on_param_value(m);
    return std::nullopt;
  }
  if (m.id() != kGimbalDeviceAttitudeStatus) return std::nullopt;
  if (s_.gimbal_component_id && frame.component_id != *s_.gimbal_component_id) return std::nullopt;
  // The gimbal device's own word before the autopilot's: ArduPilot repeats a device's state from its own
  // component, and reports a servo mount's demanded angles there.
  const bool device = frame.component_id != s_.autopilot_component_id;
  if (!gimbal_reporter_ || (device && reported_by_autopilot())) {
    gimbal_reporter_ = frame.component_id;
    spdlog::info("the gimbal's state comes from component {}{}", frame.component_id,
                 device ? " (a gimbal device)" : " (the autopilot's own: a gimbal on its outputs)");
  }
  if (frame.component_id != *gimbal_reporter_) return std::nullopt;
  if (!device) ask_mount_type(now);
  return gimbal_reading(m, body, now);
}

std::optional<GimbalReading> MavlinkPayload::gimbal_reading(const mav::Message& m, const Quat& body, double now) {
  Quat q(m.get("q", 0), m.get("q", 1), m.get("q", 2), m.get("q", 3));
  if (!(q.norm() > 0.5)) return std::nullopt;  // NaN or zero: no attitude
  q.normalize();
  GimbalReading g;
  g.stamp = now;
  Vec3 rate_ned(m.get("angular_velocity_x"), m.get("angular_velocity_y"), m.get("angular_velocity_z"));
  if (gimbal_drive() != GimbalDrive::Flagged) {
    // A gimbal on the autopilot's outputs (a servo mount, PX4's own): the angles it drives the joints to,
    // relative to the body on every axis, whatever its flags say of the frame it was asked in.
    g.camera = Quat(mav::camera_of(body, q.toRotationMatrix())).normalized();
  } else {
    const auto flags = static_cast<std::uint32_t>(m.get("flags"));
    const bool yaw_in_vehicle =
        (flags & kYawInVehicleFrame) != 0 || ((flags & kYawInEarthFrame) == 0 && (flags & kYawLock) == 0);
    if (yaw_in_vehicle) {
      const Eigen::AngleAxisd heading(heading_ned(body), Vec3::UnitZ());
      q = Quat(heading) * q;
      rate_ned = heading * rate_ned;
    }
    g.camera = mav::attitude_ned_to_enu(q);
  }
  g.rate = mav::ned_to_enu(rate_ned);
  if (!all_finite(g.rate)) {
    // Not reported (a servo mount knows none): from the attitude's change since the last state.
    g.rate = Vec3::Zero();
    if (last_gimbal_ && now > last_gimbal_->stamp) {
      const Eigen::AngleAxisd turn(g.camera * last_gimbal_->camera.conjugate());
      g.rate = turn.angle() * turn.axis() / (now - last_gimbal_->stamp);
    }
  }
  g.joints = gimbal_joints(body, g.camera);
  g.at_limit = at_a_stop(g.joints, s_.stops);
  last_gimbal_ = g;
  return g;
}

void MavlinkPayload::on_gimbal_information(const mav::Message& m) {
  GimbalStops& st = s_.stops;
  // MAVLink's pitch is positive up, the layer's tilt positive down.
  if (sane(m.get("pitch_min"), m.get("pitch_max"))) {
    st.tilt_min = -m.get("pitch_max");
    st.tilt_max = -m.get("pitch_min");
  }
  if (sane(m.get("yaw_min"), m.get("yaw_max")))
    st.pan_limit = std::min({std::abs(m.get("yaw_min")), std::abs(m.get("yaw_max")), kPi});
  if (sane(m.get("roll_min"), m.get("roll_max")))
    st.roll_limit = std::min(std::abs(m.get("roll_min")), std::abs(m.get("roll_max")));
  spdlog::info("the gimbal manager's limits: tilt {:.0f} to {:.0f} deg (down), pan +-{:.0f}, roll +-{:.0f}",
               rad2deg(st.tilt_min), rad2deg(st.tilt_max), rad2deg(st.pan_limit), rad2deg(st.roll_limit));
}

void MavlinkPayload::take_gimbal(double now) {
  if (gimbal_configure_sent_) return;
  gimbal_configure_sent_ = true;
  // cinefleet primary in control; the secondary left as it is (-1); every gimbal device (0).
  commands_.send(mav::kCmdDoGimbalManagerConfigure,
                 {static_cast<float>(s_.system_id), static_cast<float>(s_.component_id), -1, -1, 0, 0, 0}, now,
                 [this](std::optional<CommandResult> r) {
                   gimbal_configured_ = r && *r == CommandResult::Accepted;
                   if (!gimbal_configured_) {
                     spdlog::error("the gimbal manager refused control to cinefleet: {}",
                                   r ? mav::to_string(*r) : std::string("no answer"));
                     gimbal_configure_sent_ = false;  // asked again with the next command
                   }
                 });
  commands_.send(kCmdRequestMessage, {static_cast<float>(kGimbalManagerInformation), 0, 0, 0, 0, 0, 0}, now);
}

void MavlinkPayload::command_gimbal(const Quat& camera, const Quat& body, double now) {
  if (!s_.autopilot_system_id) return;
  take_gimbal(now);
  Quat q;
  std::uint32_t flags = 0;
  switch (gimbal_drive()) {
    case GimbalDrive::Px4Outputs:
      q = Quat(mav::relative_to_body(body, camera.toRotationMatrix()));
      break;
    case GimbalDrive::ServoMount:
      q = Quat(servo_mount_target(body, camera));
      flags = kRollLock | kPitchLock | kYawInVehicleFrame;
      break;
    case GimbalDrive::Flagged:
      q = mav::attitude_enu_to_ned(camera);
      flags = kRollLock | kPitchLock | kYawLock | kYawInEarthFrame;
      break;
  }
  q.normalize();
  auto f = mav::make_frame("GIMBAL_MANAGER_SET_ATTITUDE",
                           {{"target_system", static_cast<double>(*s_.autopilot_system_id)},
                            {"target_component", static_cast<double>(s_.autopilot_component_id)},
                            {"flags", static_cast<double>(flags)},
                            {"q", q.w(), 0},
                            {"q", q.x(), 1},
                            {"q", q.y(), 2},
                            {"q", q.z(), 3},
                            {"angular_velocity_x", kNaN},
                            {"angular_velocity_y", kNaN},
                            {"angular_velocity_z", kNaN}});
  if (f) send(*f);
}

void MavlinkPayload::camera_problem(const std::string& problem) {
  spdlog::warn("{}", problem);
  camera_.problem = problem;
  if (on_camera_change_) on_camera_change_(camera_);
}

void MavlinkPayload::camera_command(std::uint16_t command, const std::array<float, 7>& params, double now,
                                    const std::function<void(CameraReading&)>& apply) {
  commands_.send_to(s_.camera_component_id, command, params, now, [this, command, apply](auto r) {
    if (!r || *r != CommandResult::Accepted) {
      const std::string answer = r ? mav::to_string(*r) : std::string("no answer");
      // The footage is what matters: a start refused is the camera's problem; the lens's refusals are logged.
      if (command == mav::kCmdVideoStartCapture) {
        camera_problem("not recorded: the camera refused to start recording (VIDEO_START_CAPTURE: " + answer + ")");
      } else {
        spdlog::warn("the camera refused command {}: {}", command, answer);
      }
      return;
    }
    apply(camera_);
    if (on_camera_change_) on_camera_change_(camera_);
  });
}

void MavlinkPayload::command_camera(const CameraRequest& request, double now) {
  if (!s_.autopilot_system_id) return;
  const CameraRequest before = asked_.value_or(CameraRequest{!request.recording, -1.0, !request.autofocus});
  asked_ = request;
  // A camera that never started recording is not told to stop (its refusal of the start was said).
  const bool stop_unstarted = !request.recording && !camera_.recording && asked_before_;
  asked_before_ = true;
  if (request.recording != before.recording && !stop_unstarted) {
    camera_command(request.recording ? mav::kCmdVideoStartCapture : mav::kCmdVideoStopCapture, {0, 0, 0, 0, 0, 0, 0},
                   now, [request, now](CameraReading& c) {
                     c.recording = request.recording;
                     c.recording_since = request.recording ? now : -1.0;
                     if (request.recording) c.problem.clear();
                   });
  }
  if (std::abs(request.zoom - before.zoom) > 1e-6) {
    const double share = std::clamp((request.zoom - 1.0) / (s_.max_zoom - 1.0), 0.0, 1.0) * 100.0;
    camera_command(mav::kCmdSetCameraZoom, {mav::kZoomTypeRange, static_cast<float>(share), 0, 0, 0, 0, 0}, now,
                   [request](CameraReading& c) { c.zoom = request.zoom; });
  }
  if (request.autofocus != before.autofocus) {
    // Without autofocus, focus at infinity: what an aerial shot of a scene tens of metres away wants.
    camera_command(mav::kCmdSetCameraFocus,
                   {static_cast<float>(request.autofocus ? mav::kFocusTypeAuto : mav::kFocusTypeRange),
                    request.autofocus ? 0.0F : 100.0F, 0, 0, 0, 0, 0},
                   now, [request](CameraReading& c) { c.autofocus = request.autofocus; });
  }
}

void MavlinkPayload::tick(double now) {
  commands_.tick(now);
}

}  // namespace cf::ual
