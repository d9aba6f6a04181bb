#include "cf/shot_executor/behaviours.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cf/common/shots/camera_model.hpp"

namespace cf::executor {
namespace {

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

double horizontal_bearing(const Vec3& from, const Vec3& to, double fallback) {
  const Vec2 d = (to - from).head<2>();
  return d.norm() > 1.0 ? std::atan2(d.y(), d.x()) : fallback;
}

}  // namespace

// The bar must be long against the offset it carries: the frame's heading noise (target noise / bar)
// is multiplied by the offset at the drone.
void TakeOffBehaviour::activate(const Inputs& in, double now, ExecutorOutputs& out) {
  started_ = now;
  last_request_ = now;
  target_z_ =
      action_.navigation.waypoints.empty() ? in.vehicle.position.z() + 10.0 : action_.navigation.waypoints.back().z();
  out.vehicle = VehicleRequest{VehicleRequest::Kind::TakeOff, Vec3(0, 0, target_z_ - in.vehicle.position.z()), 0, 0};
}

BehaviourResult TakeOffBehaviour::run(const Inputs& in, double now, double, ExecutorOutputs& out) {
  const auto fs = in.vehicle.flight_state;
  if (fs == FlightState::FlyingAuto && std::abs(in.vehicle.position.z() - target_z_) < s_.takeoff_tolerance)
    return {Progress::Done, ""};
  if (fs == FlightState::Emergency) return {Progress::Failed, "vehicle in emergency during take-off"};
  // A refusal may pass (an autopilot still warming up); the same one again and again does not.
  if (in.refusal != nullptr && in.refusal->stamp >= started_ && in.refusal->stamp > last_refusal_) {
    last_refusal_ = in.refusal->stamp;
    if (++refusals_ >= s_.takeoff_refusals) {
      return {Progress::Failed, "take-off refused " + std::to_string(refusals_) + " times: " + in.refusal->reason};
    }
  }
  // The vehicle layer may have refused (still landed-disarmed): ask again once a second.
  if (fs == FlightState::LandedDisarmed && now - last_request_ > 1.0) {
    last_request_ = now;
    out.vehicle = VehicleRequest{VehicleRequest::Kind::TakeOff, Vec3(0, 0, target_z_ - in.vehicle.position.z()), 0, 0};
  }
  if (fs != FlightState::LandedDisarmed && !armed_at_) armed_at_ = now;
  if (!armed_at_ && now - started_ > s_.takeoff_arming_timeout) {
    return {Progress::Failed, "the vehicle did not arm within " + fixed(s_.takeoff_arming_timeout) + " s"};
  }
  if (armed_at_ && now - *armed_at_ > s_.navigation_timeout_margin + target_z_)
    return {Progress::Failed, "take-off did not complete"};
  return {};
}

void GoToBehaviour::send(std::size_t i, const Inputs& in, ExecutorOutputs& out) const {
  const auto& wps = action_.navigation.waypoints;
  const bool last = i + 1 == wps.size();
  const Vec3 from = i == 0 ? in.vehicle.position : wps[i - 1];
  double yaw = horizontal_bearing(from, wps[i], in.vehicle.yaw);
  if (last && action_.navigation.yaw) yaw = *action_.navigation.yaw;
  out.vehicle = VehicleRequest{VehicleRequest::Kind::GoTo, wps[i], yaw, action_.navigation.speed};
}

void GoToBehaviour::activate(const Inputs& in, double now, ExecutorOutputs& out) {
  started_ = now;
  double length = 0.0;
  Vec3 prev = in.vehicle.position;
  for (const auto& w : action_.navigation.waypoints) {
    length += (w - prev).norm();
    prev = w;
  }
  const double speed = action_.navigation.speed > 0 ? action_.navigation.speed : 2.0;
  deadline_ = now + 2.0 * length / speed + s_.navigation_timeout_margin;
  const auto& wps = action_.navigation.waypoints;
  pass_through_.assign(wps.size(), false);
  for (std::size_t i = 0; i + 1 < wps.size(); ++i) {
    const Vec3 in_dir = wps[i] - (i == 0 ? in.vehicle.position : wps[i - 1]);
    const Vec3 out_dir = wps[i + 1] - wps[i];
    pass_through_[i] = in_dir.norm() > 1e-6 && out_dir.norm() > 1e-6 &&
                       angle_between(in_dir, out_dir) < deg2rad(s_.corner_max_turn_deg);
  }
  if (!action_.navigation.waypoints.empty()) send(0, in, out);
}

BehaviourResult GoToBehaviour::run(const Inputs& in, double now, double dt, ExecutorOutputs& out) {
  const auto& wps = action_.navigation.waypoints;
  if (wps.empty()) return {Progress::Done, ""};
  // On the way to a shot, the camera already turns to the shot's first framing.
  if (action_.navigation.look_at && in.has_gimbal) {
    const Vec3 los = *action_.navigation.look_at - in.vehicle.position;
    if (los.norm() > 1.0) {
      const Vec3 rate =
          gimbal_.update(in.camera, level_look_rotation(los, in.vehicle.yaw), dt, in.gimbal_at_limit, in.vehicle.yaw);
      if (all_finite(rate)) {
        out.gimbal_rate = rate;
        out.gimbal_attitude = Quat(gimbal_.target());
      }
    }
  }
  if (in.vehicle.flight_state != FlightState::FlyingAuto)
    return {Progress::Failed, std::string("go-to while ") + to_string(in.vehicle.flight_state)};
  const Vec3 to_next = wps[next_] - in.vehicle.position;
  const double distance = to_next.norm();
  // As the autopilot flies a go-to: straight at the waypoint, slowing down on the last metres.
  const double cruise = action_.navigation.speed > 0 ? action_.navigation.speed : 2.0;
  out.preferred_velocity =
      distance > 1e-6 ? Vec3(to_next * (std::min(cruise, s_.tracking.kp * distance) / distance)) : Vec3::Zero();
  const bool reached = (distance < s_.arrival_radius && in.vehicle.velocity.norm() < s_.arrival_speed) ||
                       (pass_through_[next_] && distance < s_.corner_radius);
  if (reached) {
    if (next_ + 1 == wps.size()) {
      const bool yaw_ok =
          !action_.navigation.yaw || std::abs(wrap_angle(*action_.navigation.yaw - in.vehicle.yaw)) < deg2rad(8);
      if (yaw_ok) return {Progress::Done, ""};
    } else {
      send(++next_, in, out);
    }
  }
  if (now > deadline_) return {Progress::Failed, "go-to did not arrive in time"};
  return {};
}

void LandBehaviour::activate(const Inputs&, double now, ExecutorOutputs& out) {
  started_ = now;
  out.vehicle = VehicleRequest{VehicleRequest::Kind::Land};
}

BehaviourResult LandBehaviour::run(const Inputs& in, double now, double, ExecutorOutputs&) {
  if (in.vehicle.flight_state == FlightState::LandedDisarmed) return {Progress::Done, ""};
  if (now - started_ > s_.navigation_timeout_margin + 120.0) return {Progress::Failed, "landing did not complete"};
  return {};
}

ShootingBehaviour::ShootingBehaviour(const PlannedAction& action, std::optional<double> start_time,
                                     const ExecutorSettings& s)
    : shot_(action.shot),
      action_id_(action.id),
      start_time_(start_time),
      run_up_(action.run_up),
      s_(s),
      geometry_(action.shot),
      rt_(action.shot),
      trailer_(trailer_length(action.shot)),
      smoother_(s.rt_smoothing_bandwidth),
      drone_(s.tracking),
      gimbal_(s.gimbal) {}

std::optional<TargetTrack> ShootingBehaviour::target(const std::string& id, double now, const Inputs& in) {
  const auto it = in.targets.find(id);
  if (it != in.targets.end() && !it->second.stale) last_good_[id] = it->second;
  const auto good = last_good_.find(id);
  if (good == last_good_.end()) {
    const bool known = in.targets.count(id) != 0;
    target_problem_ = known ? "its estimate is stale" : "no estimate received";
    return std::nullopt;
  }
  if (now - good->second.stamp > s_.target_hold_time) {
    target_problem_ = "last good estimate " + std::to_string(now - good->second.stamp) + " s old";
    return std::nullopt;
  }
  TargetTrack t = good->second;
  t.position += t.velocity * (now - t.stamp);  // the estimate is a little old: bring it to now
  return t;
}

std::optional<RtFrame> ShootingBehaviour::raw_rt(double tau, double now, double dt, bool holding, const Inputs& in) {
  if (shot_.rt_mode == RtMode::VirtualTraj) return rt_.frame_at(tau);
  const auto t = target(shot_.rt_target, now, in);
  if (!t) return std::nullopt;
  // A target's estimate is smoothed first (each fix moves it by a step), then put on the rail or taken as
  // it is. While holding, the smoother only follows it.
  if (holding) {
    smoother_.reset(t->position, t->velocity);
  } else {
    smoother_.update(t->position, t->velocity, dt);
  }
  if (shot_.rt_mode == RtMode::VirtualPath) {
    return projected_on_rail(rt_.rail(), smoother_.position(), smoother_.velocity());
  }
  RtFrame f;
  f.origin = smoother_.position();
  f.velocity = smoother_.velocity();
  // The bar gives the heading; before the shot (tau <= 0) it stays as planned: the velocity of a
  // target waiting at its start is noise.
  f.heading = trailer_.heading();
  return f;
}

std::optional<Vec3> ShootingBehaviour::visual_line_of_sight(const std::optional<Vec3>& gps_point, double now,
                                                            const Inputs& in) {
  if (!s_.vision_enabled || shot_.st_type != StType::Real || shot_.st_source == TargetSource::Gps ||
      in.vision == nullptr)
    return std::nullopt;
  if (now - in.vision->stamp > s_.vision_timeout) {  // no recent image: the detector is behind or stopped
    vision_problem_ = "the newest image is " + fixed(now - in.vision->stamp) + " s old";
    return std::nullopt;
  }
  const VisualBlob* best = nullptr;
  const auto track = gps_point ? target(shot_.st_target, now, in) : std::nullopt;
  if (track) {
    // GPS to find the target in the image: the blob nearest the direction the estimate had at the
    // exposure (the estimate taken back to then, seen from where the camera was), within the gate.
    const Vec3 then = track->position - track->velocity * (now - in.vision->stamp);
    const Vec3 gps_then = then - in.vision->camera_position;
    double nearest = s_.vision_gate;
    double nearest_any = kPi;
    for (const auto& b : in.vision->blobs) {
      const double off = angle_between(b.line_of_sight, gps_then);
      if (b.confidence >= s_.vision_min_confidence) nearest_any = std::min(nearest_any, off);
      if (b.confidence >= s_.vision_min_confidence && off < nearest) {
        nearest = off;
        best = &b;
      }
    }
    if (best == nullptr) {
      vision_problem_ = in.vision->blobs.empty() ? "no blob in the image"
                        : nearest_any < kPi
                            ? "the nearest blob is " + fixed(rad2deg(nearest_any)) + " deg from the GPS direction"
                            : "no confident blob";
      return std::nullopt;
    }
    // Vision measures the estimate's error as seen then; the image is old, so the camera points along
    // today's estimate corrected by that error, not along the old line of sight.
    const Quat correction = Quat::FromTwoVectors(gps_then, best->line_of_sight);
    return (correction * Vec3(*gps_point - in.vehicle.position)).normalized();
  }
  if (shot_.st_source == TargetSource::Visual) {
    for (const auto& b : in.vision->blobs) {  // largest first: the first confident one
      if (b.confidence >= s_.vision_min_confidence) {
        best = &b;
        break;
      }
    }
  }
  if (best == nullptr) {
    vision_problem_ = "no confident blob";
    return std::nullopt;
  }
  return best->line_of_sight;
}

std::optional<Vec3> ShootingBehaviour::shooting_target(const RtFrame& frame, double now, const Inputs& in) {
  switch (shot_.st_type) {
    case StType::None:
      return std::nullopt;
    case StType::Virtual:
      return frame.origin;
    case StType::Real: {
      const auto t = target(shot_.st_target, now, in);
      if (t) return t->position;
      return std::nullopt;
    }
  }
  return std::nullopt;
}

void ShootingBehaviour::activate(const Inputs& in, double now, ExecutorOutputs&) {
  start_frame_ = rt_.frame_at(0.0);  // the plan's RT start until a target estimate gives the real one
  if (shot_.rt_mode == RtMode::ActualTarget) start_frame_.heading = deg2rad(shot_.rt_heading_deg);
  trailer_.reset(start_frame_);  // raw_rt takes an actual target's heading from the bar
  if (shot_.rt_mode != RtMode::VirtualTraj) {
    // A chained shot's first step may be past tau 0: the smoother starts on the estimate now.
    if (const auto f = raw_rt(0.0, now, 0.0, true, in)) hold_at(*f);
    trailer_.reset(start_frame_);
  } else {
    // On a rail the trailer starts where the drone waits: at the run-up pose, if there is a run-up.
    trailer_.reset(rt_.frame_at(run_up_clock(-run_up_ - 1.0, run_up_).tau));
  }
  drone_.reset(in.vehicle.velocity);
  gimbal_.reset();
}

BehaviourResult ShootingBehaviour::run(const Inputs& in, double now, double dt, ExecutorOutputs& out) {
  if (in.vehicle.flight_state != FlightState::FlyingAuto) {
    return {Progress::Failed, std::string("shot while ") + to_string(in.vehicle.flight_state)};
  }
  const bool scheduled = start_time_.has_value();
  const double tau = scheduled ? std::min(now - *start_time_, shot_.duration) : -run_up_ - 1.0;
  if (scheduled && tau >= 0.0 && started_ < 0.0) {
    started_ = now;
    recording_ = true;
    out.camera = CameraRequest{true, framing_zoom(shot_.framing), true, s_.iso, s_.white_balance, shot_.id};
  }
  const ShotClock clock = run_up_clock(tau, run_up_);
  const bool exact = shot_.rt_mode == RtMode::VirtualTraj;  // a rail known in advance
  const bool holding = tau <= -run_up_ || (run_up_ <= 0.0 && tau <= 0.0);
  role_ = holding ? AvoidanceRole::Waiting : AvoidanceRole::Shooting;
  auto raw = raw_rt(clock.tau, now, dt, holding, in);
  if (!raw)
    return {Progress::Failed, "shot " + shot_.id + " lost its target '" + shot_.rt_target + "': " + target_problem_};
  // Before a scheduled start, an RT from a target is taken where it will be on the shot's clock: the
  // drone waits where the shot will begin (or its run-up), not where the target is now, and a run-up
  // reaches the start under way with it. A prediction far ahead multiplies the estimate's velocity
  // error: until the last seconds the wait is where the target will be s_.target_lookahead on.
  const bool ahead = !exact && scheduled && tau < 0.0;
  if (ahead) *raw = ahead_of_time(*raw, std::min(clock.tau - tau, run_up_ / 2 + s_.target_lookahead));
  RtFrame frame;
  if (holding) {
    // Holding: on a rail, its run-up (or start) pose; with a target, the frame follows the RT's current
    // start (a real target may still move).
    if (!exact) hold_at(*raw);
    frame = exact ? *raw : start_frame_;
    trailer_.reset(frame);
  } else {
    // A rail's frame is kept in shot-clock time (its trailer advances by dt * clock.rate); its rates
    // become mission-time rates below.
    frame = trailer_.update(*raw, exact || ahead ? dt * clock.rate : dt);
  }
  const auto st_point = shooting_target(frame, now, in);
  const auto seen = visual_line_of_sight(st_point, now, in);
  if (shot_.st_type == StType::Real && !st_point && !seen) {
    return {Progress::Failed,
            "shot " + shot_.id + " lost its shooting target '" + shot_.st_target + "': " + target_problem_};
  }
  ShotReference ref = geometry_.reference(frame, start_frame_, clock.tau, st_point);
  // The camera looks at the ST from where the drone is, not from its reference: a drone pushed off it
  // (giving way, lagging, in a gust) keeps its target in frame. Vision points the camera where the
  // target is seen; the GPS estimate only finds it in the image.
  if (shot_.st_type != StType::None && st_point) {
    const Vec3 los = *st_point - in.vehicle.position;
    if (los.norm() > 1e-6) ref.camera_direction = los.normalized();
  }
  if (seen) ref.camera_direction = *seen;
  if (recording_ && s_.vision_enabled && shot_.st_type == StType::Real && shot_.st_source != TargetSource::Gps) {
    pointing_log_.step(seen.has_value(), now, shot_.id, shot_.st_target, vision_problem_, out);
  }
  // On a rail every motion of the reference runs on the shot clock (still while holding).
  if (exact || ahead) ref.velocity *= clock.rate;
  const double yaw_rate_ff = has_last_yaw_ && dt > 0 ? wrap_angle(ref.yaw - last_yaw_ref_) / dt : 0.0;
  last_yaw_ref_ = ref.yaw;
  has_last_yaw_ = true;
  const VelocityCommand cmd =
      drone_.update(in.vehicle.position, in.vehicle.yaw, ref, std::clamp(yaw_rate_ff, -1.0, 1.0), dt);
  std::optional<Vec3> rate;
  if (in.has_gimbal) {
    rate = gimbal_.update(in.camera, level_look_rotation(ref.camera_direction, ref.yaw), dt, in.gimbal_at_limit,
                          in.vehicle.yaw);
  }
  if (!all_finite(cmd.velocity) || !std::isfinite(cmd.yaw_rate) || (rate && !all_finite(*rate))) {
    out.vehicle = VehicleRequest{VehicleRequest::Kind::Hold};
    out.gimbal_rate = Vec3::Zero();
    out.gimbal_attitude = Quat(in.camera);
    return {Progress::Failed, "non-finite command from shot " + shot_.id + ": stopped", true};
  }
  out.velocity = cmd;
  if (rate) {
    out.gimbal_rate = *rate;
    out.gimbal_attitude = Quat(gimbal_.target());
  }
  if (scheduled && now >= *start_time_ + shot_.duration) return {Progress::Done, ""};
  return {};
}

RtFrame ShootingBehaviour::ahead_of_time(const RtFrame& rt, double seconds) const {
  RtFrame f = rt;
  if (shot_.rt_mode == RtMode::VirtualPath) {
    const Rail& rail = rt_.rail();
    f.s = std::clamp(rt.s + rt.s_rate * seconds, 0.0, rail.length());
    f.origin = rail.point_at(f.s);
    f.heading = rail.heading_at(f.s);
    f.velocity = rt.s_rate * rail.tangent_at(f.s);
    return f;
  }
  f.origin = rt.origin + rt.velocity * seconds;
  return f;
}

void ShootingBehaviour::hold_at(const RtFrame& rt) {
  start_frame_.origin = rt.origin;
  start_frame_.velocity = rt.velocity;
  start_frame_.s = rt.s;
  start_frame_.s_rate = rt.s_rate;
  if (shot_.rt_mode == RtMode::VirtualPath) start_frame_.heading = rt.heading;
}

void ShootingBehaviour::stop(const Inputs&, double, ExecutorOutputs& out) {
  pointing_log_.finish(shot_.id, out);
  if (recording_) out.camera = CameraRequest{false, framing_zoom(shot_.framing), true, s_.iso, s_.white_balance, ""};
  recording_ = false;
}

void PointingSourceLog::step(bool by_vision, double now, const std::string& shot, const std::string& target,
                             const std::string& why_not, ExecutorOutputs& out) {
  ++steps_;
  if (by_vision) ++vision_steps_;
  if (by_vision_ == by_vision) return;
  const bool first = !by_vision_.has_value();
  by_vision_ = by_vision;
  if (first && by_vision) return;  // the normal case needs no note
  const std::string when = fixed(now);
  out.notes.push_back("shot " + shot + ": " +
                      (by_vision ? "vision sees '" + target + "' again at t=" + when + " s"
                                 : "vision does not see '" + target + "' at t=" + when + " s (" + why_not +
                                       "): GPS points the camera"));
}

void PointingSourceLog::finish(const std::string& shot, ExecutorOutputs& out) const {
  if (steps_ == 0) return;
  out.notes.push_back("shot " + shot + ": vision pointed the camera " +
                      std::to_string(static_cast<int>(
                          std::lround(100.0 * static_cast<double>(vision_steps_) / static_cast<double>(steps_)))) +
                      " % of the shot");
}

std::unique_ptr<Behaviour> make_behaviour(const ExecutorOrder& order, const ExecutorSettings& s) {
  switch (order.kind) {
    case ExecutorOrderKind::Navigate:
      switch (order.action.kind) {
        case ActionKind::TakeOff:
          return std::make_unique<TakeOffBehaviour>(order.action, s);
        case ActionKind::GoTo:
          return std::make_unique<GoToBehaviour>(order.action, s);
        case ActionKind::Land:
          return std::make_unique<LandBehaviour>(s);
        case ActionKind::Shoot:
          return nullptr;
      }
      return nullptr;
    case ExecutorOrderKind::PrepareShot:
      return std::make_unique<ShootingBehaviour>(order.action, std::nullopt, s);
    case ExecutorOrderKind::StartShot:
      return std::make_unique<ShootingBehaviour>(order.action, order.start_time, s);
    case ExecutorOrderKind::Stop:
      return nullptr;
  }
  return nullptr;
}

}  // namespace cf::executor
