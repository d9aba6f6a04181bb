#include "cf/ual/mavlink_vehicle.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "cf/common/log.hpp"
#include "cf/common/mavlink/ned.hpp"
#include "cf/ual/mavlink/arming_readiness.hpp"

namespace cf::ual {

namespace mav = cf::mavlink;
using mav::CommandResult;
using mav::FlightMode;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr std::uint32_t kHeartbeat = 0;
constexpr std::uint32_t kCommandAck = 77;
constexpr std::uint32_t kCurrentMode = 436;
constexpr std::uint32_t kLocalPositionNed = 32;
constexpr std::uint32_t kBatteryStatus = 147;
constexpr std::uint32_t kEvent = 410;
constexpr std::uint32_t kCurrentEventSequence = 411;
// Events asked for again when the layer first hears of them: what the autopilot said before it listened
// (PX4 reports its arming checks once, at start-up and when they change, and only "Arming denied" on
// each refusal).
constexpr std::uint16_t kEventsCatchUp = 64;

// Whether sequence number `a` is `b` or after it, the 16-bit counter wrapping round.
bool at_or_after(std::uint16_t a, std::uint16_t b) {
  return static_cast<std::uint16_t>(a - b) < 0x8000;
}
// s a mode the autopilot took on its own waits for its words before it is told.
constexpr double kModeLossWordsWait = 0.5;

// libevents' log levels (the low nibble of EVENT.log_levels: what the ground is told) past Debug: its
// protocol's own events (an arming check's summary), not words for a person.
constexpr int kEventLevelProtocol = 8;
// s a refusal waits for the autopilot's words about it.
constexpr double kRefusalTextWait = 1.0;

// What the vehicle layer asks the autopilot to stream, and how often (Hz): position, attitude and the
// gimbal's attitude at the telemetry rate, the rest slower; HEARTBEAT and CURRENT_MODE faster than their
// usual 1 Hz, so that a mode the autopilot left on its own is noticed within 0.2 s (an autopilot takes
// one of the two: ArduPilot the heartbeat, PX4 CURRENT_MODE); EKF_STATUS_REPORT (ArduPilot's) for its
// readiness to arm.
struct Interval {
  std::uint32_t message;
  double rate;  // 0: the telemetry rate
};
constexpr std::array<Interval, 12> kIntervals{{{0, 5},
                                               {kCurrentMode, 5},
                                               {33, 0},
                                               {32, 0},
                                               {31, 0},
                                               {24, 5},
                                               {245, 5},
                                               {147, 1},
                                               {1, 1},
                                               {242, 1},
                                               {285, 0},
                                               {193, 2}}};

// s after a mode was accepted in which the autopilot may still report the one it left.
constexpr double kModeReportWindow = 2.5;
// s a warning of the autopilot's may be older than the failsafe it explains (BATTERY_STATUS comes once a
// second, its words at once; a mode change is seen at the next heartbeat).
constexpr double kFailsafeTextAge = 3.0;

const char* charge_state_name(int state) {
  switch (state) {
    case 2:
      return "low";
    case 3:
      return "critical";
    case 4:
      return "emergency";
    default:
      return "charge state unknown";
  }
}

// Refusals of an arming that a settling autopilot gives (its checks not passed yet).
bool may_pass(std::optional<CommandResult> r) {
  return r && (*r == CommandResult::Denied || *r == CommandResult::Failed || *r == CommandResult::TemporarilyRejected);
}

}  // namespace

MavlinkVehicle::MavlinkVehicle(const VehicleSettings& vehicle, const MavlinkSettings& settings, FrameSink sink)
    : Vehicle(vehicle),
      s_(settings),
      sink_(std::move(sink)),
      commands_(aimed_at(settings.commands, settings.autopilot_system_id.value_or(1), settings.autopilot_component_id),
                [this](const mav::Frame& f) { send(f); }),
      fence_upload_({settings.autopilot_system_id.value_or(1), settings.autopilot_component_id, 1.0, 3},
                    [this](const mav::Frame& f) { send(f); }),
      drag_(settings.drag),
      disagreement_(settings.disagreement) {}

void MavlinkVehicle::discover(const mav::Frame& frame) {
  if (frame.message_id != kHeartbeat || frame.component_id != s_.autopilot_component_id) return;
  const mav::Message m(frame);
  if (static_cast<std::uint8_t>(m.get("autopilot")) == mav::kAutopilotInvalid) return;  // not an autopilot
  s_.autopilot_system_id = frame.system_id;
  commands_.set_target_system(frame.system_id);
  fence_upload_.set_target_system(frame.system_id);
  spdlog::info("the autopilot is system {} (the first heard)", frame.system_id);
}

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

std::optional<VehicleTiming> MavlinkVehicle::timing() const {
  const auto ap = autopilot();
  if (!ap) return std::nullopt;
  return *ap == mav::Autopilot::Px4 ? s_.px4_timing : s_.ardupilot_timing;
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
  if (!s_.autopilot_system_id) discover(frame);
  if (!s_.autopilot_system_id) return std::nullopt;  // before its first heartbeat: whose it is, is not known
  if (frame.system_id != *s_.autopilot_system_id) {
    ++counters_.from_others;
    return std::nullopt;
  }
  last_frame_ = now;
  const mav::Message m(frame);
  if (m.id() == kCommandAck) {  // the autopilot's, or its camera's (each sender knows its own commands)
    const auto to = static_cast<std::uint8_t>(m.get("target_system"));
    if (to == 0 || to == s_.system_id) commands_.on_ack(m, now);
    return std::nullopt;
  }
  if (frame.component_id != s_.autopilot_component_id) return std::nullopt;  // its gimbal's, its camera's
  if (m.id() == 40 || m.id() == 51 || m.id() == 47) {  // MISSION_REQUEST(_INT), MISSION_ACK: the fence's upload
    fence_upload_.on_message(m, now);
    return std::nullopt;
  }
  if (m.id() == kEvent) {
    on_event(m, now);
    return std::nullopt;
  }
  if (m.id() == kCurrentEventSequence) {
    const auto latest = static_cast<std::uint16_t>(m.get("sequence"));
    if (!first_event_) first_event_ = static_cast<std::uint16_t>(latest + 1);  // the next one is said now
    follow_events(latest);
    return std::nullopt;
  }
  const bool position = telemetry_.on_message(m, now);
  if (m.id() == kLocalPositionNed) {
    disagreement_.add(m.get("time_boot_ms") * 1e-3, Vec3(m.get("x"), m.get("y"), m.get("z")),
                      Vec3(m.get("vx"), m.get("vy"), m.get("vz")));
  }
  if (m.id() == kHeartbeat) {
    if (!connected_) on_connected(now);
    if (link_lost_) spdlog::warn("the autopilot's heartbeat is back: {}", backend_description());
    link_lost_ = false;
  }
  if (m.id() == kHeartbeat || m.id() == kCurrentMode) watch_mode(now);
  if (m.id() == kBatteryStatus) watch_battery(now);
  if (!position) return std::nullopt;
  VehicleState st = telemetry_.state();
  st.flight_state = derive_flight_state();
  // The velocity of the position published, not the estimator's where the two disagree: PX4 on SIH said
  // 0.8 m/s for seconds of a hover coming to rest (a go-to's arrival waits for "nearly stopped").
  st.velocity -= mav::ned_to_enu(disagreement_.velocity());
  on_backend_state(st, now);
  return state(now);
}

void MavlinkVehicle::on_connected(double now) {
  connected_ = true;
  const auto ap = autopilot();
  spdlog::info("autopilot system {} component {} is {}", *s_.autopilot_system_id, s_.autopilot_component_id,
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
                     // Each autopilot streams some of these its own way (PX4 its heartbeat at 1 Hz and
                     // CURRENT_MODE instead, ArduPilot no CURRENT_MODE): said, not an error.
                     if (!r || *r != CommandResult::Accepted) {
                       spdlog::info("the autopilot did not set the interval of message {}: {}", id,
                                    r ? mav::to_string(*r) : std::string("no answer"));
                     }
                   });
  }
}

bool MavlinkVehicle::taking_off() const {
  return std::any_of(steps_.begin(), steps_.end(),
                     [](const Step& st) { return st.command == mav::kCmdComponentArmDisarm; });
}

bool MavlinkVehicle::arming_may_go(double now) {
  if (now < retry_at_) return false;
  if (!last_try_.empty()) return true;  // the last try is under way
  const auto blocker = arming_blocker(telemetry_);
  if (!blocker) {
    if (!ready_since_) ready_since_ = now;
    if (!waiting_for_.empty()) spdlog::info("the autopilot is ready to arm");
    waiting_for_.clear();
    return true;
  }
  ready_since_.reset();
  if (now - takeoff_asked_.value_or(now) > s_.ready_timeout) {
    // Asked all the same, once: the autopilot says why in its own words (or arms: what it streams
    // looked worse than it is).
    last_try_ = fmt::format("not ready to arm after {:.0f} s: {}", s_.ready_timeout, *blocker);
    spdlog::warn("the autopilot was {}: asking it to arm all the same", last_try_);
    return true;
  }
  if (*blocker != waiting_for_) {
    const std::string& said = telemetry_.last_prearm_text();
    spdlog::info("take-off waits for the autopilot: {}{}", *blocker, said.empty() ? "" : " (it said \"" + said + "\")");
  }
  waiting_for_ = *blocker;
  return false;
}

void MavlinkVehicle::run_steps(double now) {
  if (step_waiting_ || steps_.empty()) return;
  // A take-off (it starts by arming) waits for the fence and for the autopilot to be ready to arm.
  if (taking_off()) {
    if (s_.require_fence) {
      if (fence_state_ == FenceState::Pending || fence_state_ == FenceState::Uploading) return;
      if (fence_state_ == FenceState::Rejected) {
        steps_.clear();
        takeoff_altitude_.reset();
        refuse("take-off refused: the autopilot refused the mission's fence: " + fence_why_);
        return;
      }
    }
    if (!arming_may_go(now)) return;
  }
  step_waiting_ = true;
  const Step& step = steps_.front();
  commands_.send(step.command, step.params, now, [this, step](std::optional<CommandResult> r) {
    step_waiting_ = false;
    on_step_done(step, r);
  });
}

void MavlinkVehicle::on_step_done(const Step& step, std::optional<CommandResult> r) {
  if (r && *r == CommandResult::Accepted) {
    if (!steps_.empty()) steps_.pop_front();
    if (steps_.empty()) takeoff_asked_.reset();
    if (!taking_off()) last_try_.clear();
    run_steps(latest_);
    return;
  }
  if (!last_try_.empty() && taking_off()) {
    steps_.clear();
    takeoff_altitude_.reset();
    takeoff_asked_.reset();
    held_refusal_ =
        HeldRefusal{"take-off refused: the autopilot was " + last_try_ + "; asked to arm all the same, it refused " +
                        step.what + ": " + (r ? mav::to_string(*r) : std::string("no answer")),
                    telemetry_.texts(), latest_ + kRefusalTextWait};
    last_try_.clear();
    return;
  }
  // An autopilot that just looked ready may still refuse while its checks settle: again, a little later.
  if (taking_off() && may_pass(r) && ready_since_ && latest_ - *ready_since_ < s_.arming_grace) {
    ++counters_.arming_retries;
    retry_at_ = latest_ + s_.arming_retry;
    spdlog::warn("the autopilot refused {}: {}{}; trying again in {:.0f} s", step.what, mav::to_string(*r),
                 telemetry_.last_text().empty() ? "" : " (it said \"" + telemetry_.last_text() + "\")",
                 s_.arming_retry);
    return;
  }
  steps_.clear();
  takeoff_altitude_.reset();
  takeoff_asked_.reset();
  refused(step.what, r);
}

void MavlinkVehicle::release_refusal(double now) {
  if (!held_refusal_) return;
  const bool spoke = telemetry_.texts() > held_refusal_->texts_before;
  if (!spoke && now < held_refusal_->until) return;
  // Its pre-arm words if it ever said any (the reason it will not arm), else whatever it said last.
  const std::string& said =
      telemetry_.last_prearm_text().empty() ? telemetry_.last_text() : telemetry_.last_prearm_text();
  not_ready_ = held_refusal_->what + (said.empty() ? "" : " (it said \"" + said + "\")");
  held_refusal_.reset();
  refuse(not_ready_);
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
  // Its last words, and its pre-arm reason where that is another (PX4 says "Arming denied: Resolve system
  // health failures first", its checks say which).
  const std::string& said = telemetry_.last_text();
  const std::string& checks = telemetry_.last_prearm_text();
  if (!said.empty())
    last_refusal_ += " (it said \"" + said + "\"" +
                     (checks.empty() || checks == said ? "" : "; its pre-arm checks: \"" + checks + "\"") + ")";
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
      mode_seen_ = false;
      mode_accepted_at_ = latest_;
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
  if (taking_off()) return;  // asked again while it waits for the autopilot: the same take-off
  // It waited its time once: asked again while still not ready, it says so at once.
  if (!not_ready_.empty() && arming_blocker(telemetry_)) {
    take_off_blocked_ = true;
    refuse(not_ready_);
    return;
  }
  not_ready_.clear();
  steps_.clear();
  takeoff_asked_ = now();
  ready_since_.reset();
  retry_at_ = -1e9;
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
  if (std::any_of(steps_.begin(), steps_.end(), [](const Step& st) { return st.command == mav::kCmdNavTakeoff; }))
    return;  // the take-off waiting for the autopilot already climbs there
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

void MavlinkVehicle::backend_velocity(const Vec3& velocity, double yaw_rate,
                                      const std::optional<TrajectoryTarget>& reference) {
  velocity_ = velocity;
  yaw_rate_ = yaw_rate;
  reference_ = reference;
  reference_at_ = now();
  start_stream(Stream::Velocity);
  // Each of the executor's setpoints goes out as it comes (waiting for the stream's next tick would add
  // up to a period of delay to the control loop); the stream only fills the gaps.
  stream_setpoint(now());
}

void MavlinkVehicle::backend_go_to(const Vec3& target, double yaw, double speed) {
  if (stream_ != Stream::Point) {
    // The point sets off with the drone: where it is, at its speed towards the goal.
    point_ = telemetry_.state().position;
    const Vec3 to_goal = target - point_;
    point_speed_ = to_goal.norm() > 1e-6 ? std::max(0.0, telemetry_.state().velocity.dot(to_goal.normalized())) : 0.0;
  }
  goal_ = target;
  yaw_ = yaw;
  speed_ = std::max(speed, 0.1);
  start_stream(Stream::Point);
}

void MavlinkVehicle::backend_hold() {
  point_ = telemetry_.state().position;
  point_speed_ = 0.0;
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
  watch_link(now);
  commands_.tick(now);
  release_refusal(now);
  tell_mode_loss(now);
  fence_upload_.tick(now);
  if (fence_state_ == FenceState::Pending && connected_ && on_ground(flight_state())) upload_fence(now);
  run_steps(now);
  if (stream_ == Stream::None) return;
  if (stream_ == Stream::Point) move_point(dt);
  if (const auto v = streamed_velocity())
    drag_.learn(stream_ == Stream::Point ? point_ : reference_->position, *v,
                stream_ == Stream::Point ? point_acceleration_ : reference_->acceleration, telemetry_.state().position,
                dt);
  if (now - last_setpoint_sent_ >= 0.9 / s_.setpoint_rate) stream_setpoint(now);
  const auto ap = autopilot();
  if (!ap) return;
  const auto mode = mav::flight_mode(*ap, telemetry_.status().custom_mode);
  // PX4 takes OFFBOARD only once it has had setpoints a while; ArduPilot flies them in GUIDED.
  // In the mode it streams for (ArduPilot was put in GUIDED to take off), it expects to stay there.
  if (mode == FlightMode::Offboard && !mode_lost_) {
    expected_mode_ = FlightMode::Offboard;
    mode_seen_ = true;
  }
  const bool streamed = *ap == mav::Autopilot::ArduPilot || now - stream_since_ >= s_.offboard_prestream;
  if (mode != FlightMode::Offboard && !mode_requested_ && !mode_lost_ && streamed)
    request_mode(FlightMode::Offboard, now);
}

std::optional<Vec3> MavlinkVehicle::streamed_velocity() const {
  if (stream_ == Stream::Velocity && reference_) return reference_->velocity;
  if (stream_ == Stream::Point) {
    const Vec3 to_goal = goal_ - point_;
    return to_goal.norm() > 1e-3 ? Vec3(to_goal.normalized() * point_speed_) : Vec3::Zero();
  }
  return std::nullopt;
}

void MavlinkVehicle::move_point(double dt) {
  // The point runs to the goal as the vehicle can follow: it speeds up and brakes at the vehicle's
  // acceleration (a target that stops dead makes the autopilot overshoot), and never gets more than a
  // second's flight ahead of the drone (one held back by wind or its limits is not asked to catch up).
  const double a = timing().value_or(VehicleTiming{}).acceleration;
  const Vec3 to_goal = goal_ - point_;
  const double d = to_goal.norm();
  const double lead = (point_ - telemetry_.state().position).norm();
  double v = std::min({speed_, std::sqrt(2.0 * a * d), point_speed_ + a * dt});
  if (lead >= std::max(2.0, speed_)) v = std::min(v, point_speed_);  // no faster while it is that far ahead
  point_acceleration_ = dt > 0 && d > 1e-6 ? Vec3(to_goal.normalized() * ((v - point_speed_) / dt)) : Vec3::Zero();
  point_speed_ = d > 1e-6 ? v : 0.0;
  if (d > 1e-6) point_ += to_goal.normalized() * std::min(d, v * dt);
}

void MavlinkVehicle::watch_link(double now) {
  if (!connected_ || link_lost_) return;
  const double silent = now - last_frame_;
  const double no_heartbeat = now - telemetry_.status().last_heartbeat;
  if (silent <= s_.link_timeout && no_heartbeat <= s_.heartbeat_timeout) return;
  link_lost_ = true;
  const std::string why =
      silent > s_.link_timeout
          ? fmt::format("nothing from the autopilot for {:.1f} s: emergency", silent)
          : fmt::format("no heartbeat from the autopilot for {:.1f} s (its other frames come): emergency",
                        no_heartbeat);
  spdlog::error("{}", why);
  lose_backend(why);
}

void MavlinkVehicle::stream_setpoint(double now) {
  // A plain velocity (avoidance, a velocity setpoint without a reference), or a position, velocity and
  // acceleration target: a shot's reference carried on to now (the stream fills in between the
  // executor's setpoints), or the go-to's point; the latter two with what the vehicle's loop leaves out
  // (drag) and with how far its velocity estimate is from its position's (its position loop holds the
  // estimate off the target by that much otherwise).
  Vec3 at = telemetry_.state().position;
  Vec3 velocity = velocity_;
  Vec3 acceleration = Vec3::Zero();
  std::uint16_t ignore = mav::kIgnoreAcceleration | mav::kIgnorePosition | mav::kIgnoreYaw;
  if (stream_ == Stream::Velocity && reference_) {
    const double age = std::clamp(now - reference_at_, 0.0, 0.2);
    at = reference_->position + reference_->velocity * age + 0.5 * reference_->acceleration * age * age;
    velocity = reference_->velocity + reference_->acceleration * age;
    acceleration = reference_->acceleration + drag_.feed_forward(velocity);
    velocity += mav::ned_to_enu(disagreement_.velocity());
    ignore = mav::kIgnoreYaw;
  } else if (stream_ == Stream::Point) {
    at = point_;
    velocity = streamed_velocity().value_or(Vec3::Zero());
    acceleration = point_acceleration_ + drag_.feed_forward(velocity);
    velocity += mav::ned_to_enu(disagreement_.velocity());
    ignore = mav::kIgnoreYawRate;
  }
  const auto local = telemetry_.to_local_ned(at);
  if (!local) return;  // where the autopilot's local origin is is not known yet
  const Vec3 v = mav::enu_to_ned(velocity);
  const Vec3 a = mav::enu_to_ned(acceleration);
  auto f = mav::make_frame("SET_POSITION_TARGET_LOCAL_NED",
                           {{"time_boot_ms", std::floor(now * 1000.0)},
                            {"target_system", static_cast<double>(s_.autopilot_system_id.value_or(1))},
                            {"target_component", static_cast<double>(s_.autopilot_component_id)},
                            {"coordinate_frame", mav::kFrameLocalNed},
                            {"type_mask", static_cast<double>(ignore)},
                            {"x", local->x()},
                            {"y", local->y()},
                            {"z", local->z()},
                            {"vx", v.x()},
                            {"vy", v.y()},
                            {"vz", v.z()},
                            {"afx", a.x()},
                            {"afy", a.y()},
                            {"afz", a.z()},
                            {"yaw", mav::yaw_enu_to_ned(yaw_)},
                            {"yaw_rate", -yaw_rate_}});
  if (!f) return;
  send(*f);
  last_setpoint_sent_ = now;
  ++counters_.setpoints;
}

void MavlinkVehicle::watch_mode(double now) {
  const auto ap = autopilot();
  if (!ap || !expected_mode_ || mode_requested_) return;
  // Landed, the autopilot goes back to a mode of its own (PX4 to the one chosen before its landing).
  if (*expected_mode_ == FlightMode::Land && telemetry_.status().landed == mav::LandedState::OnGround) return;
  const auto mode = mav::flight_mode(*ap, telemetry_.status().custom_mode);
  if (mode == *expected_mode_) {
    mode_seen_ = true;
    return;
  }
  // A report sent before the switch took effect (PX4's come once a second or faster, after the answer).
  if (!telemetry_.status().armed || (!mode_seen_ && now - mode_accepted_at_ < kModeReportWindow)) return;
  ++counters_.mode_losses;
  mode_lost_ = true;
  stream_ = Stream::None;
  // The emergency at once (the flight state); the notice once its words had time to come: why it took the
  // drone, said just before or just after (ArduPilot's "Circle fence breached" follows the heartbeat).
  mode_loss_ = PendingModeLoss{
      fmt::format("the autopilot left {} for {} on its own (a failsafe or the pilot)", mav::to_string(*expected_mode_),
                  mav::mode_name(*ap, telemetry_.status().custom_mode)),
      now + kModeLossWordsWait};
  expected_mode_.reset();
}

void MavlinkVehicle::tell_mode_loss(double now) {
  if (!mode_loss_ || now < mode_loss_->tell_at) return;
  const std::string why = mode_loss_->what + its_words(now) + ": emergency";
  mode_loss_.reset();
  spdlog::error("{}", why);
  notify(VehicleNotice::Kind::AutopilotLost, why);
}

void MavlinkVehicle::follow_events(std::uint16_t latest) {
  if (!events_) return;
  // From the first word of them, or past a gap (the link drops some): ask for those not heard.
  const std::uint16_t from = event_sequence_           ? static_cast<std::uint16_t>(*event_sequence_ + 1)
                             : latest < kEventsCatchUp ? std::uint16_t{0}
                                                       : static_cast<std::uint16_t>(latest - kEventsCatchUp);
  if (!event_sequence_ || (latest != from && at_or_after(latest, from))) {
    if (auto f = mav::make_frame("REQUEST_EVENT",
                                 {{"first_sequence", static_cast<double>(from)},
                                  {"last_sequence", static_cast<double>(latest)},
                                  {"target_system", static_cast<double>(s_.autopilot_system_id.value_or(1))},
                                  {"target_component", static_cast<double>(s_.autopilot_component_id)}})) {
      send(*f);
    }
  }
  if (!event_sequence_ || at_or_after(latest, *event_sequence_)) event_sequence_ = latest;
}

void MavlinkVehicle::on_event(const mav::Message& m, double now) {
  // Each sequence once: those asked for again may have come already.
  const auto sequence = static_cast<std::uint16_t>(m.get("sequence"));
  if (!event_sequence_) {
    first_event_ = sequence;
    follow_events(sequence);  // its first: those said before the layer listened too
  }
  if (!heard_events_.insert(sequence).second) return;
  if (heard_events_.size() > 4u * kEventsCatchUp) heard_events_.erase(heard_events_.begin());
  if (!event_sequence_ || at_or_after(sequence, *event_sequence_)) event_sequence_ = sequence;
  ++counters_.events;
  const auto id = static_cast<std::uint32_t>(m.get("id"));
  const int level = static_cast<int>(m.get("log_levels")) & 0x0f;
  std::array<std::uint8_t, 40> arguments{};
  for (std::size_t k = 0; k < arguments.size(); ++k) arguments[k] = static_cast<std::uint8_t>(m.get("arguments", k));
  const auto words = events_ ? events_->describe(id, arguments) : std::nullopt;
  if (!words) {
    ++counters_.events_untold;
    spdlog::info("autopilot: event {} (component {}, sub-id {}){}", id, id >> 24, id & 0xffffff,
                 events_ ? ": not in the events metadata" : ": no events metadata (ual.mavlink.px4_events)");
    return;
  }
  if (level >= kEventLevelProtocol) {
    spdlog::debug("autopilot: {}", words->text);
    return;
  }
  // An arming check's failure is why it will not take off when it is an error and about take-off (PX4
  // also reports, as errors, checks of modes the drone is not armed in: "No offboard signal").
  const bool keeps_it_down = words->group == "arming_check" && level <= mav::kSeverityError &&
                             (!words->modes || !takeoff_modes_ || (*words->modes & *takeoff_modes_) != 0);
  const bool said_now = at_or_after(sequence, *first_event_);
  telemetry_.set_event_text(words->text, level, keeps_it_down, said_now, now);
}

std::string MavlinkVehicle::its_words(double now) const {
  std::string said;
  for (const auto& w : telemetry_.last_words()) {
    if (now - w.time < kFailsafeTextAge) said += (said.empty() ? "\"" : ", \"") + w.text + "\"";
  }
  return said.empty() ? "" : " (it said " + said + ")";
}

void MavlinkVehicle::watch_battery(double now) {
  const bool low = telemetry_.state().battery_low;
  if (!low || !telemetry_.status().armed) {
    battery_low_told_ = low && battery_low_told_;
    return;
  }
  if (battery_low_told_) return;
  battery_low_told_ = true;
  // Its words, said just before (ArduPilot's "Battery 1 is low 12.60V used 180 mAh", "Battery Failsafe").
  const std::string why = fmt::format("the autopilot's battery failsafe: {} with {:.0f} % left{}",
                                      charge_state_name(telemetry_.status().battery_charge_state),
                                      100 * telemetry_.state().battery, its_words(now));
  spdlog::error("{}", why);
  notify(VehicleNotice::Kind::BatteryLow, why);
}

FlightState MavlinkVehicle::derive_flight_state() {
  const auto& st = telemetry_.status();
  if (link_lost_) return FlightState::Emergency;
  const double z = telemetry_.state().position.z();
  // Disarmed on the ground is landed, whatever took it there (a failsafe's landing included).
  if (!st.armed) {
    landing_ = false;
    return FlightState::LandedDisarmed;
  }
  if (mode_lost_ || st.system_status == mav::kStateEmergency) return FlightState::Emergency;
  if (takeoff_altitude_) {
    // Over at its altitude, or when the autopilot ends its own take-off mode (PX4 holds a few decimetres
    // short of it, where its estimator's altitude puts the target).
    const auto ap = autopilot();
    const FlightMode mode = ap ? mav::flight_mode(*ap, st.custom_mode) : FlightMode::Other;
    if (mode == FlightMode::Takeoff) takeoff_mode_seen_ = true;
    const bool autopilot_done = takeoff_mode_seen_ && mode == FlightMode::Hold;
    if (z < *takeoff_altitude_ - s_.takeoff_tolerance && !autopilot_done) return FlightState::TakingOff;
    takeoff_altitude_.reset();
    takeoff_mode_seen_ = false;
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
