#include "cf/ual/mavlink_payload.hpp"

#include <cmath>
#include <limits>

#include "cf/common/log.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/common/mavlink/ned.hpp"

namespace cf::ual {

namespace mav = cf::mavlink;
using mav::CommandResult;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr std::uint32_t kGimbalDeviceAttitudeStatus = 285;
constexpr std::uint32_t kCommandAck = 77;

bool at_a_stop(const Vec3& joints, const GimbalStops& s) {
  return std::abs(joints.x()) >= s.roll_limit - s.margin || joints.y() <= s.tilt_min + s.margin ||
         joints.y() >= s.tilt_max - s.margin || std::abs(joints.z()) >= s.pan_limit - s.margin;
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
      commands_(aimed_at(settings.commands, settings.autopilot_system_id, settings.autopilot_component_id),
                [this](const mav::Frame& f) { send(f); }) {}

void MavlinkPayload::send(const mav::Frame& f) {
  mav::Frame out = f;
  out.system_id = s_.system_id;
  out.component_id = s_.component_id;
  sink_(out);
}

std::optional<GimbalReading> MavlinkPayload::on_frame(const mav::Frame& frame, const Quat& body, double now) {
  if (frame.system_id != s_.autopilot_system_id) return std::nullopt;
  const mav::Message m(frame);
  if (m.id() == kCommandAck) {
    const auto to = static_cast<std::uint8_t>(m.get("target_system"));
    if (to == 0 || to == s_.system_id) commands_.on_ack(m, now);
    return std::nullopt;
  }
  if (m.id() != kGimbalDeviceAttitudeStatus || frame.component_id != s_.gimbal_component_id) return std::nullopt;
  const Quat q_ned(m.get("q", 0), m.get("q", 1), m.get("q", 2), m.get("q", 3));
  if (!(q_ned.norm() > 0.5)) return std::nullopt;  // NaN or zero: no attitude
  GimbalReading g;
  g.stamp = now;
  g.camera = mav::attitude_ned_to_enu(q_ned.normalized());
  g.rate = mav::ned_to_enu(Vec3(m.get("angular_velocity_x"), m.get("angular_velocity_y"), m.get("angular_velocity_z")));
  if (!all_finite(g.rate)) g.rate = Vec3::Zero();
  g.joints = gimbal_joints(body, g.camera);
  g.at_limit = at_a_stop(g.joints, s_.stops);
  return g;
}

void MavlinkPayload::command_gimbal(const Vec3& rate_enu, double now) {
  if (!gimbal_configure_sent_) {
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
  }
  const Vec3 w = mav::enu_to_ned(rate_enu);
  auto f = mav::make_frame("GIMBAL_MANAGER_SET_ATTITUDE",
                           {{"target_system", static_cast<double>(s_.autopilot_system_id)},
                            {"target_component", static_cast<double>(s_.autopilot_component_id)},
                            {"flags", static_cast<double>(mav::kGimbalYawInEarthFrame)},
                            {"q", kNaN, 0},
                            {"q", kNaN, 1},
                            {"q", kNaN, 2},
                            {"q", kNaN, 3},
                            {"angular_velocity_x", w.x()},
                            {"angular_velocity_y", w.y()},
                            {"angular_velocity_z", w.z()}});
  if (f) send(*f);
}

void MavlinkPayload::camera_command(std::uint16_t command, const std::array<float, 7>& params, double now,
                                    const std::function<void(CameraReading&)>& apply) {
  commands_.send_to(s_.camera_component_id, command, params, now, [this, command, apply](auto r) {
    if (!r || *r != CommandResult::Accepted) {
      spdlog::error("the camera refused command {}: {}", command, r ? mav::to_string(*r) : std::string("no answer"));
      return;
    }
    apply(camera_);
    if (on_camera_change_) on_camera_change_(camera_);
  });
}

void MavlinkPayload::command_camera(const CameraRequest& request, double now) {
  const CameraRequest before = asked_.value_or(CameraRequest{!request.recording, -1.0, !request.autofocus});
  asked_ = request;
  if (request.recording != before.recording) {
    camera_command(request.recording ? mav::kCmdVideoStartCapture : mav::kCmdVideoStopCapture, {0, 0, 0, 0, 0, 0, 0},
                   now, [request, now](CameraReading& c) {
                     c.recording = request.recording;
                     c.recording_since = request.recording ? now : -1.0;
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
