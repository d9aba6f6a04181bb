#include "cf/simulator/mavlink_vehicle_server.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "cf/common/log.hpp"
#include "cf/common/mavlink/ned.hpp"
#include "cf/common/mavlink/payload.hpp"

namespace cf::sim {

namespace mav = cf::mavlink;
using mav::CommandResult;
using mav::FlightMode;

namespace {

constexpr std::uint32_t kHeartbeat = 0;
constexpr std::uint32_t kCommandLong = 76;
constexpr std::uint32_t kSetPositionTarget = 84;
constexpr std::uint32_t kGimbalManagerSetAttitude = 282;
constexpr std::uint32_t kMissionCount = 44;
constexpr std::uint32_t kMissionItemInt = 73;
constexpr std::uint32_t kGimbalDeviceAttitudeStatus = 285;
constexpr std::uint32_t kParamRequestRead = 20;
// Its telemetry, each at 1 Hz until the companion asks for another rate.
// The local position and the attitude before the global position of the same sample: a companion pairs
// them by time_boot_ms, and cinefleet's publishes its state on the global one.
constexpr std::uint32_t kCurrentMode = 436;
constexpr std::uint32_t kEkfStatusReport = 193;
constexpr std::array<std::uint32_t, 12> kTelemetry{0,   32, 31,  33,  24,           245,
                                                   147, 1,  242, 285, kCurrentMode, kEkfStatusReport};
// What each firmware streams at its own rate, whatever it is asked (its SET_MESSAGE_INTERVAL's answer),
// and what it cannot stream at all: PX4 keeps its heartbeat at 1 Hz and has no EKF_STATUS_REPORT
// (ArduPilot's); ArduPilot has no CURRENT_MODE.
bool fixed_rate(mav::Autopilot a, std::uint32_t id) {
  return a == mav::Autopilot::Px4 && (id == kHeartbeat || id == kEkfStatusReport);
}
bool not_streamed(mav::Autopilot a, std::uint32_t id) {
  return (a == mav::Autopilot::Px4 && id == kEkfStatusReport) || (a == mav::Autopilot::ArduPilot && id == kCurrentMode);
}

// How long each firmware takes from switching on to a GPS fix and to its EKF's horizontal position from
// the GPS, and how it takes off and lands (GUIDED/AUTO.TAKEOFF and LAND with their default parameters),
// as measured on ArduPilot Copter 4.7-dev SITL and PX4 SITL with SIH.
struct FirmwareTimes {
  double gps_fix = 0.0;
  double position = 0.0;
};
FirmwareTimes firmware_times(mav::Autopilot a) {
  return a == mav::Autopilot::ArduPilot ? FirmwareTimes{10.0, 40.0} : FirmwareTimes{1.0, 2.0};
}
sim::AutopilotSettings firmware_profile(mav::Autopilot a, sim::AutopilotSettings s) {
  if (a == mav::Autopilot::ArduPilot) {
    // WPNAV_SPEED_UP 2.5 m/s after 3.4 s of spool-up; LAND 1.5 m/s down to LAND_ALT_LOW 10 m, 0.5 m/s below.
    s.takeoff_delay = 3.4, s.takeoff_speed = 2.5;
    s.landing_speed = 1.5, s.landing_speed_low = 0.5, s.landing_low_altitude = 10.0, s.auto_disarm_delay = 2.0;
  } else {
    // MPC_TKO_SPEED 1.5 m/s after its ramp (4.3 s from the order); MPC_LAND_SPEED 0.7 m/s below
    // MPC_LAND_ALT2 5 m, faster above; its land detector and COM_DISARM_LAND take 10-12 s more on SIH
    // (its estimate keeps sinking on the ground, by up to 0.8 m).
    s.takeoff_delay = 4.3, s.takeoff_speed = 1.5;
    s.landing_speed = 1.1, s.landing_speed_low = 0.7, s.landing_low_altitude = 5.0, s.auto_disarm_delay = 11.0;
  }
  return s;
}
// EKF_STATUS_FLAGS: attitude, velocities, positions (relative and absolute) and their predictions;
// before the GPS is used, without the absolute horizontal ones.
constexpr std::uint16_t kEkfFlagsReady = 0x33F;
constexpr std::uint16_t kEkfFlagsNoGps = 0x0A7;
constexpr std::uint32_t kSensorPrearmCheck = 0x10000000;
// PX4 enters OFFBOARD only with a setpoint this recent (its offboard signal is "lost" beyond COM_OF_LOSS_T,
// but the switch itself wants a live stream).
constexpr double kOffboardSignal = 0.5;
// s a simulated gimbal servo takes to close an angle error (its rate limit caps large turns).
constexpr double kGimbalServoTime = 0.05;

mav::LandedState landed_state(FlightState s) {
  switch (s) {
    case FlightState::LandedDisarmed:
    case FlightState::LandedArmed:
      return mav::LandedState::OnGround;
    case FlightState::TakingOff:
      return mav::LandedState::Takeoff;
    case FlightState::Landing:
      return mav::LandedState::Landing;
    default:
      return mav::LandedState::InAir;
  }
}

int gps_fix_type(cf::GpsFix f) {
  switch (f) {
    case cf::GpsFix::NoFix:
      return 1;
    case cf::GpsFix::Fix2D:
      return 2;
    case cf::GpsFix::Fix3D:
      return 3;
    case cf::GpsFix::Rtk:
      return 6;
  }
  return 0;
}

double heading_cdeg(double yaw_enu) {
  double deg = rad2deg(mav::yaw_enu_to_ned(yaw_enu));
  if (deg < 0) deg += 360.0;
  return std::fmod(std::round(deg * 100.0), 36000.0);
}

}  // namespace

MavlinkVehicleServer::MavlinkVehicleServer(SimDrone& drone, const LocalFrame& frame,
                                           const MavlinkServerSettings& settings, mav::FrameSink sink)
    : drone_(drone),
      frame_(frame),
      s_(settings),
      sink_(std::move(sink)),
      local_origin_(drone.model.position()),
      home_(drone.model.position()),
      gimbal_manager_(settings.dialect) {
  for (const auto id : kTelemetry) period_[id] = not_streamed(s_.dialect, id) ? -1.0 : 1.0;
  if (s_.dialect == mav::Autopilot::Px4) period_[kCurrentMode] = 2.0;
  drone_.autopilot.set_settings(firmware_profile(s_.dialect, drone_.autopilot.settings()));
}

bool MavlinkVehicleServer::has_gps_fix(double now) const {
  return now - boot_ >= firmware_times(s_.dialect).gps_fix && !drone_.gps_lost(now);
}

bool MavlinkVehicleServer::has_position(double now) const {
  return now - boot_ >= firmware_times(s_.dialect).position;
}

void MavlinkVehicleServer::send(const mav::Frame& frame, std::uint8_t component) {
  mav::Frame f = frame;
  f.system_id = s_.system_id;
  f.component_id = component == 0 ? s_.component_id : component;
  if (link_cut_) {  // an injected fault: nothing reaches the companion
    ++cut_;
    return;
  }
  sink_(f);
}

void MavlinkVehicleServer::send_message(std::string_view name, std::initializer_list<mav::FieldValue> fields) {
  auto f = mav::make_frame(name, fields);
  if (!f) {
    spdlog::error("simulated autopilot: {}", f.error().message);
    return;
  }
  send(*f);
}

void MavlinkVehicleServer::status_text(std::uint8_t severity, const std::string& text) {
  spdlog::info("{}'s autopilot says: {}", drone_.id, text);  // its own log, whether the link passes it or not
  auto f = mav::make_frame("STATUSTEXT", {{"severity", static_cast<double>(severity)}});
  if (!f) return;
  mav::PayloadWriter w(*mav::find_message("STATUSTEXT"));
  if (!w.set("severity", severity) || !w.set_text("text", text.substr(0, 50))) return;
  f->payload = w.bytes();
  send(*f);
}

void MavlinkVehicleServer::watch_link(double now) {
  const bool cut = drone_.autopilot_link_lost(now);
  if (cut != link_cut_) spdlog::warn("{}'s autopilot link {} (an injected fault)", drone_.id, cut ? "cut" : "back");
  link_cut_ = cut;
}

void MavlinkVehicleServer::on_frame(const mav::Frame& frame, double now) {
  watch_link(now);
  if (link_cut_) {
    ++cut_;
    return;
  }
  const mav::Message m(frame);
  if (m.id() != kCommandLong && m.id() != kSetPositionTarget && m.id() != kGimbalManagerSetAttitude &&
      m.id() != kMissionCount && m.id() != kMissionItemInt && m.id() != kParamRequestRead)
    return;  // its heartbeat, and what it does not act on
  const auto to = static_cast<std::uint8_t>(m.get("target_system"));
  if (to != s_.system_id && to != 0) {
    ++ignored_;
    return;
  }
  if (m.id() == kCommandLong) {
    on_command(m, now);
  } else if (m.id() == kSetPositionTarget) {
    on_setpoint(m, now);
  } else if (m.id() == kMissionCount) {
    on_fence_count(m);
  } else if (m.id() == kMissionItemInt) {
    on_fence_item(m);
  } else if (m.id() == kParamRequestRead) {
    on_param_read(m);
  } else {
    on_gimbal(m, now);
  }
}

void MavlinkVehicleServer::on_param_read(const mav::Message& m) {
  // The one parameter a companion asks of it: ArduPilot's mount type (1, a servo mount). PX4 has none
  // such; an unknown name goes unanswered.
  if (s_.dialect != mav::Autopilot::ArduPilot || m.text("param_id") != "MNT1_TYPE") return;
  auto f = mav::make_frame("PARAM_VALUE", {});
  if (!f) return;
  mav::PayloadWriter w(*mav::find_message("PARAM_VALUE"));
  if (!w.set("param_value", 1) || !w.set("param_count", 1) || !w.set("param_type", mav::kParamTypeInt8) ||
      !w.set_text("param_id", "MNT1_TYPE"))
    return;
  f->payload = w.bytes();
  send(*f);
}

void MavlinkVehicleServer::answer_fence(std::uint8_t result, const mav::Message& from) {
  fence_count_.reset();
  send_message("MISSION_ACK", {{"target_system", static_cast<double>(from.system_id())},
                               {"target_component", static_cast<double>(from.component_id())},
                               {"type", static_cast<double>(result)},
                               {"mission_type", mav::kMissionTypeFence}});
}

void MavlinkVehicleServer::request_fence_item(std::uint16_t seq, const mav::Message& from) {
  // ArduPilot asks with MISSION_REQUEST (and takes either item); PX4 too until it has had an INT item.
  const bool int_request = s_.dialect == mav::Autopilot::Px4 && fence_int_items_;
  send_message(int_request ? "MISSION_REQUEST_INT" : "MISSION_REQUEST",
               {{"target_system", static_cast<double>(from.system_id())},
                {"target_component", static_cast<double>(from.component_id())},
                {"seq", static_cast<double>(seq)},
                {"mission_type", mav::kMissionTypeFence}});
}

void MavlinkVehicleServer::on_fence_count(const mav::Message& m) {
  if (static_cast<int>(m.get("mission_type")) != mav::kMissionTypeFence) {
    answer_fence(mav::kMissionError, m);  // it takes fences only, not missions
    return;
  }
  if (s_.reject_fence) {
    status_text(mav::kSeverityError, "Geofence upload denied");
    answer_fence(mav::kMissionDenied, m);
    return;
  }
  fence_items_.clear();
  fence_int_items_ = false;
  fence_count_ = static_cast<std::uint16_t>(m.get("count"));
  if (*fence_count_ == 0) {
    fence_.clear();
    answer_fence(mav::kMissionAccepted, m);
    return;
  }
  request_fence_item(0, m);
}

void MavlinkVehicleServer::on_fence_item(const mav::Message& m) {
  if (!fence_count_ || static_cast<int>(m.get("mission_type")) != mav::kMissionTypeFence) return;
  fence_int_items_ = true;
  const auto seq = static_cast<std::size_t>(m.get("seq"));
  if (seq != fence_items_.size()) {
    request_fence_item(static_cast<std::uint16_t>(fence_items_.size()), m);  // a repeat, or one ahead
    return;
  }
  const auto command = static_cast<std::uint16_t>(m.get("command"));
  if (command != mav::kCmdNavFencePolygonVertexInclusion && command != mav::kCmdNavFencePolygonVertexExclusion) {
    answer_fence(mav::kMissionUnsupported, m);
    return;
  }
  fence_items_.push_back({command == mav::kCmdNavFencePolygonVertexInclusion, static_cast<int>(m.get("param1")),
                          GeoPoint{m.get("x") * 1e-7, m.get("y") * 1e-7, 0.0}});
  if (fence_items_.size() < *fence_count_) {
    request_fence_item(static_cast<std::uint16_t>(fence_items_.size()), m);
    return;
  }
  // Whole: vertices in runs of their polygon's count, of one kind, three or more.
  std::vector<FencePolygon> polygons;
  for (std::size_t i = 0; i < fence_items_.size();) {
    const int n = fence_items_[i].vertex_count;
    if (n < 3 || i + static_cast<std::size_t>(n) > fence_items_.size()) {
      answer_fence(mav::kMissionInvalid, m);
      return;
    }
    FencePolygon p{fence_items_[i].inclusion, {}};
    for (int k = 0; k < n; ++k) p.vertices.push_back(fence_items_[i + static_cast<std::size_t>(k)].vertex);
    polygons.push_back(std::move(p));
    i += static_cast<std::size_t>(n);
  }
  fence_ = std::move(polygons);
  answer_fence(mav::kMissionAccepted, m);
}

void MavlinkVehicleServer::on_gimbal(const mav::Message& m, double now) {
  // The gimbal manager takes commands from its primary controller only.
  if (!gimbal_primary_ || *gimbal_primary_ != std::make_pair(m.system_id(), m.component_id())) {
    ++ignored_;
    return;
  }
  const Quat q(m.get("q", 0), m.get("q", 1), m.get("q", 2), m.get("q", 3));
  const Vec3 w(m.get("angular_velocity_x"), m.get("angular_velocity_y"), m.get("angular_velocity_z"));
  gimbal_manager_.set_attitude(static_cast<std::uint32_t>(m.get("flags")), q, w, drone_.model.attitude(), now);
  steer_gimbal(now);
}

void MavlinkVehicleServer::steer_gimbal(double now) {
  const auto target = gimbal_manager_.target(drone_.model.attitude(), now);
  if (!target) return;
  // A servo-driven mount: it turns to the angle it is given at its rate limit.
  const Eigen::AngleAxisd error(Mat3(*target * drone_.gimbal.camera().transpose()));
  drone_.command_gimbal(error.angle() * error.axis() / kGimbalServoTime, now);
}

void MavlinkVehicleServer::on_command(const mav::Message& m, double now) {
  const auto to = static_cast<std::uint8_t>(m.get("target_component"));
  const bool camera = to == mav::kCompIdCamera;
  if (camera && !s_.camera) return;  // nobody there to answer (PX4 SITL has no camera)
  const CommandResult result = camera ? camera_result(m, now) : command_result(m, now);
  auto ack = mav::make_frame("COMMAND_ACK", {{"command", m.get("command")},
                                             {"result", static_cast<double>(result)},
                                             {"target_system", static_cast<double>(m.system_id())},
                                             {"target_component", static_cast<double>(m.component_id())}});
  if (ack) send(*ack, camera ? mav::kCompIdCamera : 0);
}

CommandResult MavlinkVehicleServer::camera_result(const mav::Message& m, double now) {
  auto& cam = drone_.camera;
  switch (static_cast<std::uint16_t>(m.get("command"))) {
    case mav::kCmdVideoStartCapture:
      if (!cam.recording) cam.recording_since = now;
      cam.recording = true;
      return CommandResult::Accepted;
    case mav::kCmdVideoStopCapture:
      cam.recording = false;
      cam.recording_since = -1.0;
      return CommandResult::Accepted;
    case mav::kCmdSetCameraZoom:
      if (static_cast<int>(m.get("param1")) != mav::kZoomTypeRange) return CommandResult::Unsupported;
      cam.zoom = 1.0 + std::clamp(m.get("param2"), 0.0, 100.0) / 100.0 * (s_.camera_max_zoom - 1.0);
      return CommandResult::Accepted;
    case mav::kCmdSetCameraFocus:
      cam.autofocus = static_cast<int>(m.get("param1")) == mav::kFocusTypeAuto;
      return CommandResult::Accepted;
    default:
      return CommandResult::Unsupported;
  }
}

CommandResult MavlinkVehicleServer::command_result(const mav::Message& m, double now) {
  switch (static_cast<std::uint16_t>(m.get("command"))) {
    case mav::kCmdComponentArmDisarm:
      return arm(m.get("param1") > 0.5, now);
    case mav::kCmdNavTakeoff:
      return take_off(m.get("param7"), now);
    case mav::kCmdDoSetMode:
      return set_mode(
          mav::custom_mode_of(s_.dialect, {static_cast<float>(m.get("param2")), static_cast<float>(m.get("param3"))}),
          now);
    case mav::kCmdDoGimbalManagerConfigure:
      // param1/2: the primary controller's system and component (-1: unchanged, -2: release).
      if (m.get("param1") >= 0) {
        gimbal_primary_ =
            std::make_pair(static_cast<std::uint8_t>(m.get("param1")), static_cast<std::uint8_t>(m.get("param2")));
      } else if (m.get("param1") < -1.5) {
        gimbal_primary_.reset();
      }
      return CommandResult::Accepted;
    case mav::kCmdNavLand:
      return set_mode(mav::custom_mode(s_.dialect, FlightMode::Land).value_or(0), now);
    case mav::kCmdSetMessageInterval: {
      const auto id = static_cast<std::uint32_t>(m.get("param1"));
      const double us = m.get("param2");
      if (period_.count(id) == 0) return CommandResult::Unsupported;
      if (fixed_rate(s_.dialect, id)) return CommandResult::Failed;
      if (not_streamed(s_.dialect, id)) {
        status_text(mav::kSeverityInfo, "No ap_message for mavlink id (" + std::to_string(id) + ")");
        return CommandResult::Denied;
      }
      period_[id] = us < 0 ? -1.0 : (us == 0 ? 1.0 : us * 1e-6);
      return CommandResult::Accepted;
    }
    default:
      return CommandResult::Unsupported;
  }
}

std::optional<std::string> MavlinkVehicleServer::prearm_failure(double now) const {
  const bool px4 = s_.dialect == mav::Autopilot::Px4;
  if (drone_.arming_refused(now))
    return px4 ? "Preflight Fail: Accel Sensor 0 missing" : "PreArm: 3D Accel calibration needed";
  if (!has_gps_fix(now)) return px4 ? "Arming denied: no GPS fix (Preflight Fail)" : "PreArm: GPS 1: Bad fix";
  if (!has_position(now)) return px4 ? "Preflight Fail: No valid global position" : "PreArm: Need Position Estimate";
  return std::nullopt;
}

void MavlinkVehicleServer::report_prearm(double now) {
  // ArduPilot says what fails its pre-arm checks every 30 s while disarmed, asked or not.
  constexpr double kPrearmReportPeriod = 30.0;
  if (s_.dialect != mav::Autopilot::ArduPilot || drone_.autopilot.armed() ||
      now - last_prearm_report_ < kPrearmReportPeriod)
    return;
  if (const auto why = prearm_failure(now)) {
    last_prearm_report_ = now;
    status_text(mav::kSeverityCritical, *why);
  }
}

CommandResult MavlinkVehicleServer::arm(bool on, double now) {
  auto& ap = drone_.autopilot;
  if (!on) {
    if (!drone_.model.on_ground()) return CommandResult::Denied;
    ap.disarm();
    return CommandResult::Accepted;
  }
  if (ap.armed()) return CommandResult::Accepted;
  if (const auto why = prearm_failure(now)) {
    status_text(mav::kSeverityCritical, *why);
    return CommandResult::Denied;
  }
  ap.arm(now);
  home_ = drone_.model.position();
  return CommandResult::Accepted;
}

CommandResult MavlinkVehicleServer::take_off(double param7, double now) {
  auto& ap = drone_.autopilot;
  if (!ap.armed() || !drone_.model.on_ground()) return CommandResult::Denied;
  double z = 0.0;
  if (s_.dialect == mav::Autopilot::Px4) {
    GeoPoint g = frame_.to_geo(drone_.model.position());
    g.alt = param7;  // above mean sea level
    z = frame_.to_enu(g).z();
  } else {
    if (mode_ != FlightMode::Offboard) {
      status_text(mav::kSeverityWarning, "Takeoff: not in GUIDED");
      return CommandResult::Failed;
    }
    z = home_.z() + param7;  // above home
    // GUIDED holds where the take-off ends until it is told otherwise.
    const Vec3 here = drone_.model.position();
    hold_target_at(Vec3(here.x(), here.y(), z), now);
  }
  ap.take_off(z - drone_.model.ground_height(), now);
  if (s_.dialect == mav::Autopilot::Px4) enter(FlightMode::Takeoff, now);
  return CommandResult::Accepted;
}

CommandResult MavlinkVehicleServer::set_mode(std::uint32_t custom, double now) {
  const FlightMode mode = mav::flight_mode(s_.dialect, custom);
  auto& ap = drone_.autopilot;
  switch (mode) {
    case FlightMode::Offboard:
      if (s_.dialect == mav::Autopilot::Px4 && now - target_.at > kOffboardSignal) {
        status_text(mav::kSeverityWarning, "Switching to Offboard is currently not available: no setpoints");
        return CommandResult::TemporarilyRejected;
      }
      if (s_.dialect == mav::Autopilot::ArduPilot && mode_ != FlightMode::Offboard) {
        hold_target_at(drone_.model.position(), now);  // GUIDED holds where it is until told otherwise
      }
      enter(mode, now);
      return CommandResult::Accepted;
    case FlightMode::Hold:
      ap.hold();
      enter(mode, now);
      return CommandResult::Accepted;
    case FlightMode::Land:
      if (!ap.armed()) return CommandResult::Denied;
      ap.land();
      enter(mode, now);
      return CommandResult::Accepted;
    default:
      return CommandResult::Unsupported;
  }
}

void MavlinkVehicleServer::on_setpoint(const mav::Message& m, double now) {
  if (static_cast<int>(m.get("coordinate_frame")) != mav::kFrameLocalNed) {
    ++ignored_;
    return;
  }
  const auto mask = static_cast<std::uint16_t>(m.get("type_mask"));
  Target t;
  t.has_position = (mask & mav::kIgnorePosition) == 0;
  t.position = local_origin_ + mav::ned_to_enu(Vec3(m.get("x"), m.get("y"), m.get("z")));
  if ((mask & mav::kIgnoreVelocity) == 0) t.velocity = mav::ned_to_enu(Vec3(m.get("vx"), m.get("vy"), m.get("vz")));
  t.has_yaw = (mask & mav::kIgnoreYaw) == 0;
  t.yaw = mav::yaw_ned_to_enu(m.get("yaw"));
  t.yaw_rate = (mask & mav::kIgnoreYawRate) == 0 ? -m.get("yaw_rate") : 0.0;
  t.at = now;
  target_ = t;
  ++setpoints_;
  // Its controller takes a setpoint as it comes, and again at each step while it is the latest.
  if (mode_ == FlightMode::Offboard && drone_.autopilot.flight_state() == FlightState::FlyingAuto) fly_target(now);
}

void MavlinkVehicleServer::hold_target_at(const Vec3& position, double now) {
  target_ = Target{};
  target_.has_position = true;
  target_.position = position;
  target_.has_yaw = true;
  target_.yaw = drone_.model.yaw();
  target_.at = now;
}

void MavlinkVehicleServer::fly_target(double now) {
  Vec3 v = target_.velocity;
  if (target_.has_position) v += s_.position_gain * (target_.position - drone_.model.position());
  const double yaw_rate = target_.has_yaw ? 2.0 * wrap_angle(target_.yaw - drone_.model.yaw()) : target_.yaw_rate;
  drone_.autopilot.velocity(v, yaw_rate, now);
}

namespace {

// Whether p lies inside the polygon (lat/lon as plane coordinates: fences are a few hundred metres).
bool inside(const GeoPoint& p, const std::vector<GeoPoint>& polygon) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    if ((a.lat > p.lat) != (b.lat > p.lat) && p.lon < (b.lon - a.lon) * (p.lat - a.lat) / (b.lat - a.lat) + a.lon)
      in = !in;
  }
  return in;
}

}  // namespace

bool MavlinkVehicleServer::breaches_fence() const {
  const GeoPoint here = frame_.to_geo(drone_.model.position());
  for (const auto& p : fence_) {
    if (inside(here, p.vertices) != p.inclusion) return true;
  }
  return false;
}

void MavlinkVehicleServer::failsafes(double now) {
  auto& ap = drone_.autopilot;
  if (mode_ == FlightMode::Takeoff && ap.flight_state() == FlightState::FlyingAuto) enter(FlightMode::Hold, now);
  // Its own fence, whatever the companion says (the last line of defence): out of it, it holds.
  const bool breach = ap.armed() && !drone_.model.on_ground() && !fence_.empty() && breaches_fence();
  if (breach && !breached_) {
    status_text(mav::kSeverityError, "Geofence breached: holding");
    ap.hold();
    enter(FlightMode::Hold, now);
  }
  breached_ = breach;
  if (breach) return;
  if (mode_ != FlightMode::Offboard || !ap.armed() || drone_.model.on_ground()) return;
  const double age = now - target_.at;
  if (s_.dialect == mav::Autopilot::Px4 && age > s_.offboard_loss_timeout) {
    status_text(mav::kSeverityWarning, "Failsafe activated: no offboard signal, holding (COM_OF_LOSS_T)");
    ap.hold();
    enter(FlightMode::Hold, now);
    return;
  }
  if (s_.dialect == mav::Autopilot::ArduPilot && !target_.has_position && age > s_.guided_timeout) {
    // GUIDED stops a drone whose velocity target went stale, and holds it there.
    hold_target_at(drone_.model.position(), now);
  }
  if (ap.flight_state() == FlightState::FlyingAuto) fly_target(now);
}

void MavlinkVehicleServer::enter(FlightMode mode, double now) {
  (void)now;
  if (mode == mode_) return;
  mode_ = mode;
}

void MavlinkVehicleServer::update(double now) {
  if (!booted_) {  // switched on booted_before the mission's first step: its boot clock (time_boot_ms)
    booted_ = true;
    boot_ = now - s_.booted_before;
  }
  watch_link(now);
  failsafes(now);
  steer_gimbal(now);
  report_prearm(now);
  stream(now);
}

void MavlinkVehicleServer::stream(double now) {
  // One sensor sample for everything sent now: the global and local positions of one moment.
  std::optional<VehicleState> sensed;
  for (const auto id : kTelemetry) {
    const double period = period_[id];
    const bool due = period > 0 && (last_sent_.count(id) == 0 || now - last_sent_[id] >= 0.9 * period);
    if (!due) continue;
    last_sent_[id] = now;
    if (!sensed) sensed = drone_.sensed(now);
    send_telemetry(id, *sensed, now);
  }
}

void MavlinkVehicleServer::send_telemetry(std::uint32_t id, const VehicleState& st, double now) {
  const double boot_ms = std::floor((now - boot_) * 1000.0);
  auto& ap = drone_.autopilot;
  const GeoPoint g = frame_.to_geo(st.position);
  const Vec3 v = mav::enu_to_ned(st.velocity);
  switch (id) {
    case kHeartbeat: {
      const auto custom = mav::custom_mode(
          s_.dialect,
          mode_ == FlightMode::Takeoff && s_.dialect == mav::Autopilot::ArduPilot ? FlightMode::Offboard : mode_);
      send_message("HEARTBEAT",
                   {{"type", mav::kTypeQuadrotor},
                    {"autopilot", static_cast<double>(mav::heartbeat_autopilot(s_.dialect))},
                    {"base_mode", static_cast<double>(mav::kModeFlagCustomModeEnabled |
                                                      (ap.armed() ? mav::kModeFlagSafetyArmed : 0))},
                    {"custom_mode", static_cast<double>(custom.value_or(0))},
                    {"system_status", static_cast<double>(ap.armed() ? mav::kStateActive : mav::kStateStandby)},
                    {"mavlink_version", 3}});
      return;
    }
    case 33:
      send_message("GLOBAL_POSITION_INT", {{"time_boot_ms", boot_ms},
                                           {"lat", std::round(g.lat * 1e7)},
                                           {"lon", std::round(g.lon * 1e7)},
                                           {"alt", std::round(g.alt * 1e3)},
                                           {"relative_alt", std::round((st.position.z() - home_.z()) * 1e3)},
                                           {"vx", std::round(v.x() * 100)},
                                           {"vy", std::round(v.y() * 100)},
                                           {"vz", std::round(v.z() * 100)},
                                           {"hdg", heading_cdeg(st.yaw)}});
      return;
    case 32: {
      if (!has_position(now)) return;  // no local frame before its EKF has a position
      const Vec3 p = mav::enu_to_ned(st.position - local_origin_);
      send_message("LOCAL_POSITION_NED", {{"time_boot_ms", boot_ms},
                                          {"x", p.x()},
                                          {"y", p.y()},
                                          {"z", p.z()},
                                          {"vx", v.x()},
                                          {"vy", v.y()},
                                          {"vz", v.z()}});
      return;
    }
    case 31: {
      const Quat q = mav::attitude_enu_to_ned(st.attitude);
      send_message("ATTITUDE_QUATERNION", {{"time_boot_ms", boot_ms},
                                           {"q1", q.w()},
                                           {"q2", q.x()},
                                           {"q3", q.y()},
                                           {"q4", q.z()},
                                           {"yawspeed", -drone_.model.yaw_rate()}});
      return;
    }
    case 24:
      send_message("GPS_RAW_INT", {{"time_usec", boot_ms * 1000.0},
                                   {"fix_type", static_cast<double>(has_gps_fix(now) ? gps_fix_type(st.gps_fix) : 1)},
                                   {"lat", std::round(g.lat * 1e7)},
                                   {"lon", std::round(g.lon * 1e7)},
                                   {"alt", std::round(g.alt * 1e3)},
                                   {"eph", std::round(st.hdop * 100)},
                                   {"epv", 65535},
                                   {"vel", 65535},
                                   {"cog", 65535},
                                   {"satellites_visible", static_cast<double>(st.satellites)}});
      return;
    case 245:
      send_message("EXTENDED_SYS_STATE", {{"landed_state", static_cast<double>(landed_state(ap.flight_state()))}});
      return;
    case 147:
      send_message(
          "BATTERY_STATUS",
          {{"temperature", 32767},
           {"voltages", 16800},
           {"current_battery", -1},
           {"current_consumed", -1},
           {"energy_consumed", -1},
           {"battery_remaining", std::round(st.battery * 100)},
           {"charge_state", static_cast<double>(st.battery < s_.battery_low ? mav::kChargeLow : mav::kChargeOk)}});
      return;
    case 1: {
      // ArduPilot reports its pre-arm checks there (PX4 does not say them present).
      const bool ardupilot = s_.dialect == mav::Autopilot::ArduPilot;
      const bool prearm_ok = has_gps_fix(now) && has_position(now) && !drone_.arming_refused(now);
      send_message("SYS_STATUS",
                   {{"onboard_control_sensors_present", ardupilot ? static_cast<double>(kSensorPrearmCheck) : 0.0},
                    {"onboard_control_sensors_health", prearm_ok ? static_cast<double>(kSensorPrearmCheck) : 0.0},
                    {"voltage_battery", 16800},
                    {"current_battery", -1},
                    {"battery_remaining", std::round(st.battery * 100)}});
      return;
    }
    case kEkfStatusReport:
      send_message(
          "EKF_STATUS_REPORT",
          {{"flags", static_cast<double>(has_position(now) && has_gps_fix(now) ? kEkfFlagsReady : kEkfFlagsNoGps)}});
      return;
    case kCurrentMode: {
      const auto custom = mav::custom_mode(s_.dialect, mode_).value_or(0);
      send_message("CURRENT_MODE", {{"custom_mode", static_cast<double>(custom)},
                                    {"intended_custom_mode", static_cast<double>(custom)}});
      return;
    }
    case kGimbalDeviceAttitudeStatus: {
      // From the autopilot's own component (its gimbal is on its outputs), in its manager's frames.
      const auto r = gimbal_manager_.report(drone_.gimbal.camera(), drone_.model.attitude());
      const double nan = std::numeric_limits<double>::quiet_NaN();
      send_message("GIMBAL_DEVICE_ATTITUDE_STATUS", {{"time_boot_ms", boot_ms},
                                                     {"q", r.q.w(), 0},
                                                     {"q", r.q.x(), 1},
                                                     {"q", r.q.y(), 2},
                                                     {"q", r.q.z(), 3},
                                                     {"angular_velocity_x", nan},
                                                     {"angular_velocity_y", nan},
                                                     {"angular_velocity_z", nan},
                                                     {"flags", static_cast<double>(r.flags)},
                                                     {"gimbal_device_id", 1}});
      return;
    }
    case 242: {
      const GeoPoint h = frame_.to_geo(home_);
      const Vec3 p = mav::enu_to_ned(home_ - local_origin_);
      send_message("HOME_POSITION", {{"latitude", std::round(h.lat * 1e7)},
                                     {"longitude", std::round(h.lon * 1e7)},
                                     {"altitude", std::round(h.alt * 1e3)},
                                     {"x", p.x()},
                                     {"y", p.y()},
                                     {"z", p.z()},
                                     {"q", 1.0, 0}});
      return;
    }
    default:
      return;
  }
}

}  // namespace cf::sim
