#include "cf/ual/mavlink_vehicle.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cf/common/log.hpp"
#include "cf/common/mavlink/ned.hpp"

namespace cf::ual {

namespace mav = cf::mavlink;
using mav::CommandResult;
using mav::FlightMode;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr std::uint32_t kHeartbeat = 0;
constexpr std::uint32_t kCommandAck = 77;

// What the vehicle layer asks the autopilot to stream, and how often (Hz): position, attitude and the
// gimbal's attitude at the telemetry rate, the rest slower; HEARTBEAT faster than its usual 1 Hz, so that
// a mode the autopilot left on its own is noticed within 0.2 s.
struct Interval {
  std::uint32_t message;
  double rate;  // 0: the telemetry rate
};
constexpr std::array<Interval, 10> kIntervals{
    {{0, 5}, {33, 0}, {32, 0}, {31, 0}, {24, 5}, {245, 5}, {147, 1}, {1, 1}, {242, 1}, {285, 0}}};

}  // namespace

MavlinkVehicle::MavlinkVehicle(const VehicleSettings& vehicle, const MavlinkSettings& settings, FrameSink sink)
    : Vehicle(vehicle),
      s_(settings),
      sink_(std::move(sink)),
      commands_(aimed_at(settings.commands, settings.autopilot_system_id, settings.autopilot_component_id),
                [this](const mav::Frame& f) { send(f); }),
      fence_upload_({settings.autopilot_system_id, settings.autopilot_component_id, 1.0, 3},
                    [this](const mav::Frame& f) { send(f); }) {}

void MavlinkVehicle::set_fence(const std::vector<FencePolygon>& polygons) {
  fence_ = polygons;
  fence_state_ = FenceState::Pending;
}

void MavlinkVehicle::upload_fence(double now) {
  fence_state_ = FenceState::Uploading;
  std::size_t vertices = 0;
  for (const auto& p : fence_) vertices += p.vertices.size();
  spdlog::info("uploading the fence to the autopilot: {} polygons, {} vertices", fence_.size(), vertices);
  fence_upload_.start(fence_, now, [this](bool accepted, const std::string& why) {
    fence_state_ = accepted ? FenceState::Accepted : FenceState::Rejected;
    fence_why_ = why;
    if (accepted) {
      spdlog::info("the autopilot accepted the fence");
    } else {
      spdlog::error("the autopilot refused the fence: {}", why);
    }
    run_steps(latest_);
  });
}

std::optional<mav::Autopilot> MavlinkVehicle::autopilot() const {
  return s_.autopilot ? s_.autopilot : telemetry_.status().autopilot;
}

void MavlinkVehicle::send(const mav::Frame& frame) {
  mav::Frame f = frame;
  f.system_id = s_.system_id;
  f.component_id = s_.component_id;
  sink_(f);
}

std::optional<VehicleState> MavlinkVehicle::on_frame(const mav::Frame& frame, double now) {
  latest_ = now;
  if (frame.system_id != s_.autopilot_system_id) {
    ++counters_.from_others;
    return std::nullopt;
  }
  const mav::Message m(frame);
  if (m.id() == kCommandAck) {  // the autopilot's, or its camera's (each sender knows its own commands)
    const auto to = static_cast<std::uint8_t>(m.get("target_system"));
    if (to == 0 || to == s_.system_id) commands_.on_ack(m, now);
    return std::nullopt;
  }
  if (frame.component_id != s_.autopilot_component_id) return std::nullopt;  // its gimbal's, its camera's
  if (m.id() == 51 || m.id() == 47) {  // MISSION_REQUEST_INT, MISSION_ACK: the fence's upload
    fence_upload_.on_message(m, now);
    return std::nullopt;
  }
  const bool position = telemetry_.on_message(m, now);
  if (m.id() == kHeartbeat) {
    if (!connected_) on_connected(now);
    if (link_lost_) spdlog::warn("the autopilot's heartbeat is back: {}", backend_description());
    link_lost_ = false;
    watch_mode(now);
  }
  if (!position) return std::nullopt;
  VehicleState st = telemetry_.state();
  st.flight_state = derive_flight_state();
  on_backend_state(st, now);
  return state(now);
}

void MavlinkVehicle::on_connected(double now) {
  connected_ = true;
  const auto ap = autopilot();
  spdlog::info("autopilot system {} component {} is {}", s_.autopilot_system_id, s_.autopilot_component_id,
               ap ? mav::to_string(*ap) : "an autopilot cinefleet does not fly (HEARTBEAT.autopilot)");
  if (s_.autopilot && telemetry_.status().autopilot && *s_.autopilot != *telemetry_.status().autopilot) {
    spdlog::warn("ual.mavlink.autopilot is {} but the autopilot says it is {}", mav::to_string(*s_.autopilot),
                 mav::to_string(*telemetry_.status().autopilot));
  }
  for (const auto& i : kIntervals) {
    const double rate = i.rate > 0 ? i.rate : s_.telemetry_rate;
    commands_.send(mav::kCmdSetMessageInterval,
                   {static_cast<float>(i.message), static_cast<float>(1e6 / rate), 0, 0, 0, 0, 0}, now,
                   [id = i.message](std::optional<CommandResult> r) {
                     if (!r || *r != CommandResult::Accepted) {
                       spdlog::warn("the autopilot did not set the interval of message {}: {}", id,
                                    r ? mav::to_string(*r) : std::string("no answer"));
                     }
                   });
  }
}

void MavlinkVehicle::run_steps(double now) {
  if (step_waiting_ || steps_.empty()) return;
  // A take-off (it starts by arming) waits for the fence, and does not fly without one.
  const bool arming = std::any_of(steps_.begin(), steps_.end(),
                                  [](const Step& st) { return st.command == mav::kCmdComponentArmDisarm; });
  if (arming && s_.require_fence) {
    if (fence_state_ == FenceState::Pending || fence_state_ == FenceState::Uploading) return;
    if (fence_state_ == FenceState::Rejected) {
      steps_.clear();
      takeoff_altitude_.reset();
      refuse("take-off refused: the autopilot refused the mission's fence: " + fence_why_);
      return;
    }
  }
  step_waiting_ = true;
  const Step& step = steps_.front();
  commands_.send(step.command, step.params, now, [this, what = step.what](std::optional<CommandResult> r) {
    step_waiting_ = false;
    if (r && *r == CommandResult::Accepted) {
      if (!steps_.empty()) steps_.pop_front();
      run_steps(latest_);
      return;
    }
    steps_.clear();
    takeoff_altitude_.reset();
    refused(what, r);
  });
}

void MavlinkVehicle::refuse(const std::string& why) {
  ++counters_.refusals;
  last_refusal_ = why;
  spdlog::error("{}", why);
  notify(VehicleNotice::Kind::Refusal, why);
}

void MavlinkVehicle::refused(const std::string& what, std::optional<CommandResult> result) {
  ++counters_.refusals;
  last_refusal_ =
      "the autopilot refused " + what + ": " +
      (result ? mav::to_string(*result) : "no answer after " + std::to_string(s_.commands.retries + 1) + " tries");
  if (!telemetry_.last_text().empty()) last_refusal_ += " (it said \"" + telemetry_.last_text() + "\")";
  spdlog::error("{}", last_refusal_);
  notify(VehicleNotice::Kind::Refusal, last_refusal_);
}

void MavlinkVehicle::backend_lost() {
  // Its offboard-loss failsafe will take the mode: that is not a pilot's switch, and what the layer was
  // streaming is not what it will fly when the link is back.
  stream_ = Stream::None;
  expected_mode_.reset();
  steps_.clear();
  takeoff_altitude_.reset();
}

std::string MavlinkVehicle::backend_description() const {
  const auto ap = autopilot();
  if (!ap) return {};
  const auto& st = telemetry_.status();
  return fmt::format("{} in {}, {}", mav::to_string(*ap), mav::mode_name(*ap, st.custom_mode),
                     st.armed ? "armed" : "disarmed");
}

MavlinkVehicle::Step MavlinkVehicle::mode_step(FlightMode mode) const {
  const auto ap = autopilot().value_or(mav::Autopilot::Px4);
  const auto custom = mav::custom_mode(ap, mode).value_or(0);
  const auto p = mav::set_mode_params(ap, custom);
  return {mav::kCmdDoSetMode,
          {static_cast<float>(mav::kModeFlagCustomModeEnabled), p.custom_mode, p.custom_sub_mode, 0, 0, 0, 0},
          "mode " + mav::mode_name(ap, custom)};
}

void MavlinkVehicle::request_mode(FlightMode mode, double now) {
  mode_requested_ = true;
  const Step step = mode_step(mode);
  commands_.send(step.command, step.params, now, [this, mode, what = step.what](std::optional<CommandResult> r) {
    mode_requested_ = false;
    if (r && *r == CommandResult::Accepted) {
      expected_mode_ = mode;
      return;
    }
    refused(what, r);
  });
}

void MavlinkVehicle::backend_arm() {
  const auto ap = autopilot();
  if (!ap) {
    refused("ARM", std::nullopt);
    return;
  }
  steps_.clear();
  if (s_.require_fence && fence_state_ == FenceState::Rejected) {
    take_off_blocked_ = true;
    refuse("take-off refused: the autopilot refused the mission's fence: " + fence_why_);
    return;
  }
  // ArduPilot takes off in GUIDED only, and is put there before it arms (so it does not arm in a mode
  // where the throttle is the pilot's).
  if (*ap == mav::Autopilot::ArduPilot) steps_.push_back(mode_step(FlightMode::Offboard));
  steps_.push_back({mav::kCmdComponentArmDisarm, {1, 0, 0, 0, 0, 0, 0}, "ARM"});
  run_steps(now());
}

void MavlinkVehicle::backend_take_off(double altitude) {
  const auto ap = autopilot();
  if (!ap) return;  // backend_arm said why
  if (take_off_blocked_) {
    take_off_blocked_ = false;
    return;
  }
  stream_ = Stream::None;
  landing_ = false;
  mode_lost_ = false;
  expected_mode_.reset();
  // The layer's altitude is a height above where the drone stands (as the simulator's autopilot takes it).
  const Vec3 here = telemetry_.state().position;
  const double z = here.z() + altitude;
  float param7 = 0.0F;
  if (*ap == mav::Autopilot::Px4) {
    // PX4 climbs to an altitude above mean sea level.
    param7 = static_cast<float>(telemetry_.to_geo(Vec3(here.x(), here.y(), z))->alt);
  } else {
    // ArduPilot to an altitude above its home (where it armed).
    param7 = static_cast<float>(z - telemetry_.home().value_or(here).z());
  }
  takeoff_altitude_ = z;
  steps_.push_back({mav::kCmdNavTakeoff, {0, 0, 0, kNaN, kNaN, kNaN, param7}, "NAV_TAKEOFF"});
  run_steps(now());
}

void MavlinkVehicle::backend_land() {
  stream_ = Stream::None;
  takeoff_altitude_.reset();
  steps_.clear();
  landing_ = true;
  mode_lost_ = false;
  expected_mode_.reset();
  request_mode(FlightMode::Land, now());
}

void MavlinkVehicle::start_stream(Stream s) {
  if (stream_ == Stream::None) stream_since_ = now();
  stream_ = s;
}

void MavlinkVehicle::backend_velocity(const Vec3& velocity, double yaw_rate) {
  velocity_ = velocity;
  yaw_rate_ = yaw_rate;
  start_stream(Stream::Velocity);
  // Each of the executor's setpoints goes out as it comes (waiting for the stream's next tick would add
  // up to a period of delay to the control loop); the stream only fills the gaps.
  stream_setpoint(now());
}

void MavlinkVehicle::backend_go_to(const Vec3& target, double yaw, double speed) {
  if (stream_ != Stream::Point) point_ = telemetry_.state().position;
  goal_ = target;
  yaw_ = yaw;
  speed_ = std::max(speed, 0.1);
  start_stream(Stream::Point);
}

void MavlinkVehicle::backend_hold() {
  point_ = telemetry_.state().position;
  goal_ = point_;
  yaw_ = telemetry_.state().yaw;
  speed_ = 0.0;
  start_stream(Stream::Point);
}

void MavlinkVehicle::update(double now) {
  const double dt = std::clamp(now - last_update_, 0.0, 0.2);
  last_update_ = now;
  latest_ = now;
  if (now - last_heartbeat_sent_ >= 1.0) {
    last_heartbeat_sent_ = now;
    if (auto f = mav::make_frame("HEARTBEAT", {{"type", mav::kTypeOnboardController},
                                               {"autopilot", mav::kAutopilotInvalid},
                                               {"system_status", mav::kStateActive},
                                               {"mavlink_version", 3}})) {
      send(*f);
    }
  }
  if (connected_ && !link_lost_ && now - telemetry_.status().last_heartbeat > s_.heartbeat_timeout) {
    link_lost_ = true;
    const std::string why = fmt::format("no heartbeat from the autopilot for {:.1f} s: emergency",
                                        now - telemetry_.status().last_heartbeat);
    spdlog::error("{}", why);
    lose_backend(why);
  }
  commands_.tick(now);
  fence_upload_.tick(now);
  if (fence_state_ == FenceState::Pending && connected_ && on_ground(flight_state())) upload_fence(now);
  run_steps(now);
  if (stream_ == Stream::None) return;
  if (stream_ == Stream::Point) {
    // The point moves toward the goal at the speed asked, never more than a second's flight ahead of the
    // drone (a drone held back by wind or its limits is not asked to catch up at any speed).
    const Vec3 to_goal = goal_ - point_;
    const double lead = (point_ - telemetry_.state().position).norm();
    if (to_goal.norm() > 1e-6 && lead < std::max(2.0, speed_))
      point_ += to_goal.normalized() * std::min(to_goal.norm(), speed_ * dt);
  }
  if (now - last_setpoint_sent_ >= 0.9 / s_.setpoint_rate) stream_setpoint(now);
  const auto ap = autopilot();
  if (!ap) return;
  const auto mode = mav::flight_mode(*ap, telemetry_.status().custom_mode);
  // PX4 takes OFFBOARD only once it has had setpoints a while; ArduPilot flies them in GUIDED.
  // In the mode it streams for (ArduPilot was put in GUIDED to take off), it expects to stay there.
  if (mode == FlightMode::Offboard && !mode_lost_) expected_mode_ = FlightMode::Offboard;
  const bool streamed = *ap == mav::Autopilot::ArduPilot || now - stream_since_ >= s_.offboard_prestream;
  if (mode != FlightMode::Offboard && !mode_requested_ && !mode_lost_ && streamed)
    request_mode(FlightMode::Offboard, now);
}

void MavlinkVehicle::stream_setpoint(double now) {
  const auto local = telemetry_.to_local_ned(stream_ == Stream::Point ? point_ : telemetry_.state().position);
  if (!local) return;  // where the autopilot's local origin is is not known yet
  Vec3 velocity = velocity_;
  std::uint16_t ignore = mav::kIgnoreAcceleration;
  if (stream_ == Stream::Velocity) {
    ignore |= mav::kIgnorePosition | mav::kIgnoreYaw;
  } else {
    ignore |= mav::kIgnoreYawRate;
    const Vec3 to_goal = goal_ - point_;
    velocity = to_goal.norm() > 1e-3 ? Vec3(to_goal.normalized() * speed_) : Vec3::Zero();
  }
  const Vec3 v = mav::enu_to_ned(velocity);
  auto f = mav::make_frame("SET_POSITION_TARGET_LOCAL_NED",
                           {{"time_boot_ms", std::floor(now * 1000.0)},
                            {"target_system", static_cast<double>(s_.autopilot_system_id)},
                            {"target_component", static_cast<double>(s_.autopilot_component_id)},
                            {"coordinate_frame", mav::kFrameLocalNed},
                            {"type_mask", static_cast<double>(ignore)},
                            {"x", local->x()},
                            {"y", local->y()},
                            {"z", local->z()},
                            {"vx", v.x()},
                            {"vy", v.y()},
                            {"vz", v.z()},
                            {"yaw", mav::yaw_enu_to_ned(yaw_)},
                            {"yaw_rate", -yaw_rate_}});
  if (!f) return;
  send(*f);
  last_setpoint_sent_ = now;
  ++counters_.setpoints;
}

void MavlinkVehicle::watch_mode(double now) {
  (void)now;
  const auto ap = autopilot();
  if (!ap || !expected_mode_ || mode_requested_) return;
  const auto mode = mav::flight_mode(*ap, telemetry_.status().custom_mode);
  if (mode == *expected_mode_ || !telemetry_.status().armed) return;
  ++counters_.mode_losses;
  mode_lost_ = true;
  stream_ = Stream::None;
  const std::string why =
      fmt::format("the autopilot left {} for {} on its own (a failsafe or the pilot): emergency",
                  mav::to_string(*expected_mode_), mav::mode_name(*ap, telemetry_.status().custom_mode));
  spdlog::error("{}", why);
  notify(VehicleNotice::Kind::AutopilotLost, why);
  expected_mode_.reset();
}

FlightState MavlinkVehicle::derive_flight_state() {
  const auto& st = telemetry_.status();
  if (link_lost_ || mode_lost_ || st.system_status == mav::kStateEmergency) return FlightState::Emergency;
  const double z = telemetry_.state().position.z();
  if (!st.armed) {
    landing_ = false;
    return FlightState::LandedDisarmed;
  }
  if (takeoff_altitude_) {
    if (z < *takeoff_altitude_ - s_.takeoff_tolerance) return FlightState::TakingOff;
    takeoff_altitude_.reset();
    return FlightState::FlyingAuto;
  }
  if (st.landed == mav::LandedState::OnGround) {
    landing_ = false;
    return FlightState::LandedArmed;
  }
  const auto ap = autopilot();
  const bool land_mode = ap && mav::flight_mode(*ap, st.custom_mode) == FlightMode::Land;
  if (landing_ || land_mode || st.landed == mav::LandedState::Landing) return FlightState::Landing;
  // A take-off is over at its altitude, whatever the autopilot's landed state still says (PX4 says
  // TAKEOFF until its own, tighter, arrival; EXTENDED_SYS_STATE comes 5 times a second).
  return FlightState::FlyingAuto;
}

}  // namespace cf::ual
