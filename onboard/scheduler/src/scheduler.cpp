#include "cf/scheduler/scheduler.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

#include "cf/scheduler/landing_site.hpp"

namespace cf::scheduler {
namespace {
// Below this a start counts as on time (the link's own latency); the lateness is reported either way.
constexpr double kLateTolerance = 0.05;
}  // namespace

Status validate_plan(const DronePlan& plan) {
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    const auto& a = plan.actions[i];
    const std::string where = "action " + std::to_string(i) + " (" + a.id + ")";
    if (a.id.empty()) return make_error("action " + std::to_string(i) + " has no id");
    for (const auto& w : a.navigation.waypoints) {
      if (!all_finite(w)) return make_error(where + ": non-finite waypoint");
    }
    switch (a.kind) {
      case ActionKind::TakeOff:
      case ActionKind::GoTo:
        if (a.navigation.waypoints.empty()) return make_error(where + ": " + to_string(a.kind) + " without a waypoint");
        break;
      case ActionKind::Land:
        break;
      case ActionKind::Shoot:
        if (!(a.shot.duration > 0)) return make_error(where + ": shot duration must be > 0");
        if (a.shot.rt_path.empty() && a.shot.rt_mode != RtMode::ActualTarget)
          return make_error(where + ": shot without an RT path");
        if (!std::isfinite(a.shot.start_delay) || a.shot.start_delay < 0)
          return make_error(where + ": bad start delay");
        for (const auto& p : a.shot.rt_path) {
          if (!all_finite(p)) return make_error(where + ": non-finite RT point");
        }
        break;
    }
  }
  return {};
}

Result<RestartPolicy> parse_restart_policy(const std::string& text) {
  if (text == "resume") return RestartPolicy::Resume;
  if (text == "land") return RestartPolicy::Land;
  return make_error("'" + text + "' is not resume or land");
}

Scheduler::Scheduler(std::string drone_id, const SchedulerSettings& settings, double started_at)
    : drone_id_(std::move(drone_id)), settings_(settings), started_at_(started_at), monitor_(settings.contingency) {}

SchedulerReport Scheduler::report() const {
  SchedulerReport r{drone_id_, revision_, state_, reason_, current_, started_at_, {}};
  for (const auto& [id, e] : events_) r.events.push_back(e);
  std::sort(r.events.begin(), r.events.end(),
            [](const MissionEvent& a, const MissionEvent& b) { return a.time < b.time; });
  return r;
}

DronePlan Scheduler::flown_plan() const {
  DronePlan p;
  p.drone_id = drone_id_;
  p.revision = revision_;
  p.stamp = plan_stamp_;
  p.actions = actions_;
  p.safety = safety_;
  return p;
}

void Scheduler::set_state(SchedulerState s, std::string reason, SchedulerOutputs& out) {
  if (s == state_ && reason == reason_) return;
  state_ = s;
  reason_ = std::move(reason);
  out.status_changed = true;
}

void Scheduler::on_plan(const DronePlan& plan, double now, SchedulerOutputs& out) {
  if (plan.drone_id != drone_id_) return;
  monitor_.on_ground_contact(now);
  if (has_plan_ && plan.revision <= revision_) return;  // a duplicate or an older plan
  if (state_ == SchedulerState::Emergency) return;      // landing: no plan can be flown any more
  if (plan.stamp < started_at_) {
    if (has_plan_) return;
    // Its safety map still holds (the landing sites): what to land by if no fresh plan comes.
    if (validate_plan(plan)) safety_ = plan.safety;
    stale_plan_ = true;
    set_state(SchedulerState::Idle,
              fmt::format("started at t={:.1f} s: plan revision {} (sent at t={:.1f} s) was for the stack that ran "
                          "before; waiting for the ground's plan of what is left",
                          started_at_, plan.revision, plan.stamp),
              out);
    tick(now, out);
    return;
  }
  if (auto st = validate_plan(plan); !st) {
    if (!has_plan_)
      set_state(SchedulerState::Rejected,
                "plan revision " + std::to_string(plan.revision) + " rejected: " + st.error().message, out);
    return;
  }
  const bool running = state_ == SchedulerState::Running && current_ >= 0;
  revision_ = plan.revision;
  plan_stamp_ = plan.stamp;
  plan_offset_ = 0.0;
  has_plan_ = true;
  safety_ = plan.safety;
  out.flown_changed = true;
  // A new plan while flying: finish the current action, then the new actions (paper III.A).
  const std::size_t keep = running ? static_cast<std::size_t>(current_) + 1 : 0;
  actions_.resize(keep);
  progress_.resize(keep);
  // The ground planned from the action it last heard of. If the drone has gone on to its landing since,
  // the new actions start on the ground: the first go-to needs a take-off before it (straight up to the
  // height of its first waypoint), or it would be refused on the ground. The flown plan shows it.
  const bool lands_first = running && actions_.back().kind == ActionKind::Land;
  if (lands_first && !plan.actions.empty() && plan.actions.front().kind == ActionKind::GoTo && vehicle_) {
    PlannedAction up;
    up.id = "take-off-again";
    up.kind = ActionKind::TakeOff;
    up.navigation.waypoints = {
        Vec3(vehicle_->position.x(), vehicle_->position.y(), plan.actions.front().navigation.waypoints.front().z())};
    up.navigation.speed = safety_.cruise_speed;
    out.actions.push_back(append(std::move(up)));
  }
  for (const auto& a : plan.actions) out.actions.push_back(append(a));
  if (actions_.empty()) {
    set_state(SchedulerState::Completed, "empty plan: nothing to fly", out);
    return;
  }
  if (!running) {
    current_ = -1;
    set_state(SchedulerState::Running, "waiting for a healthy vehicle", out);
    tick(now, out);
  }
}

std::string Scheduler::health_problem(double now) const {
  if (!vehicle_) return "no vehicle state yet";
  if (now - vehicle_time_ > settings_.state_timeout) return "vehicle state is stale";
  if (vehicle_->flight_state == FlightState::Emergency) return "vehicle in emergency";
  // On the ground the take-off waits for the fix itself (the vehicle layer's readiness, the autopilot's
  // arming checks), and a fix that never comes is refused in the autopilot's words and re-planned
  // around; waiting here would hold the plan for ever without a word.
  const bool no_fix = vehicle_->gps_fix == GpsFix::NoFix || vehicle_->gps_fix == GpsFix::Fix2D;
  if (no_fix && !on_ground(vehicle_->flight_state)) return "no 3-D GPS fix";
  if (vehicle_->battery < settings_.min_battery) return "battery below " + std::to_string(settings_.min_battery);
  if (vehicle_->battery_low) return "the autopilot calls its battery low";
  return {};
}

void Scheduler::on_vehicle_state(const VehicleState& state, double now) {
  if (state.flight_state != FlightState::Emergency) {
    const FlightState f = state.flight_state;
    flew_ = f == FlightState::TakingOff || f == FlightState::FlyingAuto || f == FlightState::Landing;
  }
  vehicle_ = state;
  vehicle_time_ = now;
  monitor_.on_vehicle_state(state, now);
}

void Scheduler::on_ground_contact(double now) {
  monitor_.on_ground_contact(now);
}

bool Scheduler::airborne() const {
  if (!vehicle_) return false;
  const FlightState f = vehicle_->flight_state;
  return f == FlightState::TakingOff || f == FlightState::FlyingAuto || f == FlightState::Landing;
}

void Scheduler::on_alarm(const AlarmReport& a, double now, SchedulerOutputs& out) {
  if (a.source != kGroundSource) return;  // another drone's alarm: for the ground, not for us
  if (!a.target_drone.empty() && a.target_drone != drone_id_) return;
  monitor_.on_ground_contact(now);
  emergency(a.kind, "alarm from the ground: " + (a.message.empty() ? std::string(to_string(a.kind)) : a.message), now,
            out);
}

void Scheduler::alarm(AlarmKind kind, const std::string& message, double now, SchedulerOutputs& out) {
  out.alarms.push_back({drone_id_, kind, "", message, now});
}

void Scheduler::watch(double now, SchedulerOutputs& out) {
  if (!has_plan_) return;
  switch (monitor_.link_change(now)) {
    case LinkChange::Lost:
      on_link_lost(now, out);
      break;
    case LinkChange::Back:
      on_link_back(now, out);
      break;
    case LinkChange::None:
      break;
  }
  if (auto trigger = monitor_.check(now, airborne())) emergency(trigger->kind, trigger->message, now, out);
  watch_vehicle(now, out);
}

void Scheduler::watch_vehicle(double now, SchedulerOutputs& out) {
  if (!vehicle_) return;
  const bool lost = vehicle_->flight_state == FlightState::Emergency;
  if (lost && flew_ && state_ == SchedulerState::Running) {
    emergency(AlarmKind::Autopilot, "the vehicle layer lost the autopilot in flight", now, out);
    return;
  }
  if (!awaiting_vehicle_ || lost) return;
  const AlarmKind kind = *awaiting_vehicle_;
  awaiting_vehicle_.reset();
  if (!airborne()) {
    alarm(kind, "the vehicle layer has the autopilot back, on the ground: staying there", now, out);
    return;
  }
  EmergencyRoute route = emergency_route(safety_, vehicle_->position, vehicle_->battery, has_3d_fix(*vehicle_));
  alarm(kind, "the vehicle layer has the autopilot back: " + route.decision, now, out);
  fly_emergency_landing(std::move(route.waypoints), now, out);
}

void Scheduler::on_link_lost(double now, SchedulerOutputs& out) {
  link_lost_at_ = now - monitor_.link_silence(now);
  const auto& c = monitor_.settings();
  if (c.link_policy == LinkLossPolicy::Land || !airborne() || state_ != SchedulerState::Running) return;
  const std::string lost = "ground link lost at t=" + std::to_string(link_lost_at_).substr(0, 6) + " s";
  const std::string later =
      " (landing if it is not back within " + std::to_string(static_cast<int>(c.link_land_after)) + " s)";
  if (c.link_policy == LinkLossPolicy::Continue) {
    alarm(AlarmKind::LinkLoss, lost + ": the plan goes on" + later, now, out);
    return;
  }
  const bool interruptible = current_ >= 0 && actions_[static_cast<std::size_t>(current_)].kind != ActionKind::Land;
  if (!interruptible) return;
  auto& p = progress_[static_cast<std::size_t>(current_)];
  p.state = ActionState::Failed;
  p.end = now;
  p.reason = "interrupted: " + lost + ", holding";
  out.actions.push_back(p);
  holding_ = true;
  order(ExecutorOrderKind::Stop, static_cast<std::size_t>(current_), now, out);
  set_state(SchedulerState::Running, "holding: " + lost, out);
  alarm(AlarmKind::LinkLoss, lost + ": holding where it is" + later, now, out);
}

void Scheduler::on_link_back(double now, SchedulerOutputs& out) {
  alarm(AlarmKind::LinkLoss, "ground link back after " + std::to_string(std::lround(now - link_lost_at_)) + " s", now,
        out);
  if (!holding_) return;
  holding_ = false;
  const auto next = static_cast<std::size_t>(current_) + 1;
  set_state(SchedulerState::Running, "", out);
  if (next < actions_.size()) {
    start(next, now, out);
  } else {
    finish(out);
  }
}

void Scheduler::abandon_plan(const std::string& why, double now, SchedulerOutputs& out, bool interrupt_current) {
  const std::size_t first_pending = current_ >= 0 ? static_cast<std::size_t>(current_) + 1 : 0;
  if (current_ >= 0 && interrupt_current) {
    auto& p = progress_[static_cast<std::size_t>(current_)];
    if (p.state == ActionState::Running || p.state == ActionState::WaitingEvent || p.state == ActionState::Pending) {
      p.state = ActionState::Failed;
      p.end = now;
      p.reason = "interrupted: " + why;
      out.actions.push_back(p);
    }
  }
  for (std::size_t k = first_pending; k < progress_.size(); ++k) {
    if (progress_[k].state != ActionState::Pending) continue;
    progress_[k].state = ActionState::Cancelled;
    progress_[k].reason = "cancelled: " + why;
    out.actions.push_back(progress_[k]);
  }
}

const ActionReport& Scheduler::append(PlannedAction a) {
  a.index = static_cast<std::uint32_t>(actions_.size());
  ActionReport r;
  r.drone = drone_id_;
  r.index = a.index;
  r.id = a.id;
  r.kind = a.kind;
  actions_.push_back(std::move(a));
  progress_.push_back(r);
  return progress_.back();
}

void Scheduler::fly_emergency_landing(std::vector<Vec3> route, double now, SchedulerOutputs& out) {
  const std::size_t first = actions_.size();
  auto emergency_action = [&](ActionKind kind, const char* id, std::vector<Vec3> waypoints) {
    PlannedAction a;
    a.id = id;
    a.kind = kind;
    a.navigation.waypoints = std::move(waypoints);
    a.navigation.speed = safety_.cruise_speed;
    out.actions.push_back(append(std::move(a)));
  };
  if (!route.empty()) emergency_action(ActionKind::GoTo, "emergency-go-to", std::move(route));
  emergency_action(ActionKind::Land, "emergency-land", {});
  out.flown_changed = true;
  start(first, now, out);
}

void Scheduler::declare_emergency(AlarmKind kind, const std::string& decision, double now, SchedulerOutputs& out) {
  set_state(SchedulerState::Emergency, decision, out);
  alarm(kind, decision, now, out);
}

void Scheduler::emergency(AlarmKind kind, const std::string& why, double now, SchedulerOutputs& out) {
  if (state_ == SchedulerState::Emergency) {
    // Flying to a site needs a position: without one, land where it is after all (once: from then on the
    // running action is the landing).
    const bool on_the_way = current_ >= 0 && actions_[static_cast<std::size_t>(current_)].id == "emergency-go-to";
    if (kind == AlarmKind::GpsLoss && on_the_way) {
      abandon_plan(why, now, out);
      declare_emergency(kind, why + ": landing where it is (no position to navigate by)", now, out);
      fly_emergency_landing({}, now, out);
    }
    return;
  }
  holding_ = false;
  if (current_ >= 0 && actions_[static_cast<std::size_t>(current_)].kind == ActionKind::Land) {
    declare_emergency(kind, why + ": already landing", now, out);
    abandon_plan(why, now, out, /*interrupt_current=*/false);
    return;
  }
  abandon_plan(why, now, out);
  if (!airborne() && vehicle_ && vehicle_->flight_state == FlightState::Emergency && flew_) {
    // The shot must not fly on the moment the layer has the vehicle back.
    if (current_ >= 0) order(ExecutorOrderKind::Stop, static_cast<std::size_t>(current_), now, out);
    current_ = -1;
    awaiting_vehicle_ = kind;
    declare_emergency(kind,
                      why + ": the autopilot's own failsafe has it; the emergency landing once the layer has it back",
                      now, out);
    return;
  }
  if (!airborne()) {
    current_ = -1;
    declare_emergency(kind, why + ": on the ground, staying there", now, out);
    return;
  }
  const bool position_known = kind != AlarmKind::GpsLoss;
  EmergencyRoute route = emergency_route(safety_, vehicle_->position, vehicle_->battery, position_known);
  declare_emergency(kind, why + ": " + route.decision, now, out);
  fly_emergency_landing(std::move(route.waypoints), now, out);
}

void Scheduler::check_restart(double now, SchedulerOutputs& out) {
  if (has_plan_ || !stale_plan_ || state_ == SchedulerState::Emergency || !airborne()) return;
  const bool land_now = settings_.restart_policy == RestartPolicy::Land;
  if (!land_now && now - started_at_ < settings_.plan_wait) return;
  emergency(AlarmKind::Other,
            land_now ? std::string("restarted in flight (restart policy: land)")
                     : "restarted in flight and no plan from the ground within " +
                           std::to_string(static_cast<int>(settings_.plan_wait)) + " s",
            now, out);
}

void Scheduler::tick(double now, SchedulerOutputs& out) {
  check_restart(now, out);
  watch(now, out);
  if (state_ != SchedulerState::Running || current_ >= 0) return;
  const std::string problem = health_problem(now);
  if (!problem.empty()) {
    set_state(SchedulerState::Running, "waiting: " + problem, out);
    return;
  }
  const auto& first = actions_.front();
  const bool landed = on_ground(vehicle_->flight_state);
  if (landed && first.kind != ActionKind::TakeOff) {
    set_state(SchedulerState::Rejected,
              "plan starts with " + std::string(to_string(first.kind)) + " but the drone is on the ground", out);
    return;
  }
  set_state(SchedulerState::Running, "", out);
  start(0, now, out);
}

void Scheduler::order(ExecutorOrderKind kind, std::size_t i, double start_time, SchedulerOutputs& out) {
  ExecutorOrder o;
  o.seq = ++seq_;
  o.kind = kind;
  o.action = actions_[i];
  o.start_time = start_time;
  current_seq_ = o.seq;
  out.orders.push_back(o);
}

void Scheduler::start(std::size_t i, double now, SchedulerOutputs& out) {
  current_ = static_cast<long>(i);
  const auto& a = actions_[i];
  auto& p = progress_[i];
  if (a.kind != ActionKind::Shoot) {
    p.state = ActionState::Running;
    out.actions.push_back(p);
    order(ExecutorOrderKind::Navigate, i, now, out);
    return;
  }
  if (a.shot.start_event.empty()) {
    // An `after` shot starts once its run-up is flown, not before the plan has it.
    start_shot(i, std::max(now + a.run_up, a.planned_start + plan_offset_), now, out);
    return;
  }
  const auto ev = events_.find(a.shot.start_event);
  if (ev != events_.end()) {
    // The event came first: a late start is the drone's, reaching its start after the event's time.
    start_shot(i, ev->second.time + a.shot.start_delay, now, out, "ready late");
    return;
  }
  p.state = ActionState::WaitingEvent;
  out.actions.push_back(p);
  order(ExecutorOrderKind::PrepareShot, i, now, out);
}

void Scheduler::start_shot(std::size_t i, double scheduled, double now, SchedulerOutputs& out,
                           const char* late_because) {
  auto& p = progress_[i];
  const bool by_event = !actions_[i].shot.start_event.empty();
  p.scheduled_start = by_event ? scheduled : -1.0;
  if (by_event) plan_offset_ = std::max(scheduled, now) - actions_[i].planned_start;
  p.lateness = by_event ? std::max(0.0, now - scheduled) : 0.0;
  if (p.lateness > kLateTolerance)
    p.reason = std::string(late_because) + ": started " + std::to_string(p.lateness) + " s after event time + delay";
  p.state = ActionState::Running;
  out.actions.push_back(p);
  order(ExecutorOrderKind::StartShot, i, std::max(scheduled, now), out);
}

void Scheduler::on_event(const MissionEvent& event, double now, SchedulerOutputs& out) {
  if (!events_.emplace(event.id, event).second) return;  // each event triggers once
  out.status_changed = true;
  if (state_ != SchedulerState::Running || current_ < 0) return;
  const auto i = static_cast<std::size_t>(current_);
  if (progress_[i].state == ActionState::WaitingEvent && actions_[i].shot.start_event == event.id) {
    start_shot(i, event.time + actions_[i].shot.start_delay, now, out);
  }
}

void Scheduler::on_executor_report(const ExecutorReport& report, double now, SchedulerOutputs& out) {
  // The executor may hold an order of the process before this one: number ours after it (the executor
  // takes an order with the number it already has for a copy).
  seq_ = std::max(seq_, report.command_seq);
  if (current_ < 0 || report.command_seq != current_seq_) return;  // about an order since replaced
  const auto i = static_cast<std::size_t>(current_);
  auto& p = progress_[i];
  switch (report.state) {
    case ActionState::Running:
      if (p.state == ActionState::Running && report.start_time >= 0) {
        p.start = report.start_time;
        out.actions.push_back(p);
      }
      break;
    case ActionState::Done:
      p.state = ActionState::Done;
      if (p.start < 0) p.start = report.start_time;
      p.end = report.end_time;
      out.actions.push_back(p);
      if (i + 1 < actions_.size()) {
        start(i + 1, now, out);
      } else {
        finish(out);
      }
      break;
    case ActionState::Failed:
    case ActionState::Cancelled: {
      p.state = ActionState::Failed;
      p.end = now;
      p.reason = report.reason.empty() ? "executor reported failure" : report.reason;
      out.actions.push_back(p);
      if (report.non_finite) {
        emergency(AlarmKind::NonFinite, p.reason, now, out);
        break;
      }
      // The vehicle layer lost the autopilot and the action could not go on: that, not the next action.
      if (vehicle_ && vehicle_->flight_state == FlightState::Emergency && flew_) {
        emergency(AlarmKind::Autopilot, "the vehicle layer lost the autopilot in flight", now, out);
        break;
      }
      const bool shot = actions_[i].kind == ActionKind::Shoot;
      if (shot && i + 1 < actions_.size()) {
        start(i + 1, now, out);  // a failed shot does not strand the drone: carry on with the plan
        break;
      }
      if (actions_[i].kind == ActionKind::Land) {
        set_state(SchedulerState::Emergency, "landing failed: " + p.reason, out);
        break;
      }
      // A failed navigation: the way is not what the plan thought, so cancel the rest and land in place
      // (a take-off that never left the ground: stay there).
      const std::string why = p.id + " failed (" + p.reason + ")";
      abandon_plan(why, now, out);
      if (!airborne() && vehicle_ && on_ground(vehicle_->flight_state)) {
        current_ = -1;
        declare_emergency(AlarmKind::Other, why + ": on the ground, staying there", now, out);
        break;
      }
      declare_emergency(AlarmKind::Other, why + ": landing in place", now, out);
      fly_emergency_landing({}, now, out);
      break;
    }
    default:
      break;
  }
}

void Scheduler::finish(SchedulerOutputs& out) {
  current_ = -1;
  if (state_ == SchedulerState::Emergency) return;
  set_state(SchedulerState::Completed, "all actions done", out);
}

}  // namespace cf::scheduler
