#include "cf/mission_controller/mission_controller.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <set>

#include "cf/planner/plan_json.hpp"
#include "cf/planner/replan.hpp"

namespace cf::mission_controller {

const char* to_string(MissionState s) {
  switch (s) {
    case MissionState::Loading:
      return "loading";
    case MissionState::Planned:
      return "planned";
    case MissionState::Running:
      return "running";
    case MissionState::Completed:
      return "completed";
    case MissionState::Failed:
      return "failed";
  }
  return "?";
}

namespace {
// The record of an action sent and not yet reported on.
ActionReport pending(const std::string& drone, const PlannedAction& a) {
  ActionReport r;
  r.drone = drone;
  r.index = a.index;
  r.id = a.id;
  r.kind = a.kind;
  return r;
}
}  // namespace

bool DroneRecord::landed() const {
  return state && on_ground(state->flight_state);
}

MissionController::MissionController(Mission mission, planner::MissionPlan plan, const ControllerSettings& settings)
    : mission_(std::move(mission)), settings_(settings) {
  for (const auto& d : mission_.drones) drones_[d.id].id = d.id;
  use_plan(std::move(plan), settings_.planner);
}

void MissionController::use_plan(planner::MissionPlan plan, const planner::PlannerSettings& planner) {
  plan_ = std::move(plan);
  settings_.planner = planner;
  actions_.clear();
  flown_.clear();
  uncovered_.clear();
  for (const auto& p : plan_.plans) {
    revision_ = std::max(revision_, p.revision);
    for (const auto& a : flown_.send(p, -1)) actions_[{p.drone_id, a.index}] = pending(p.drone_id, a);
  }
  for (const auto& u : plan_.uncovered) uncovered_[u.shot_id] = u.reason;
  planned_conflicts_ = plan_.conflicts;
}

void MissionController::record(double now, const std::string& drone, const std::string& kind,
                               const std::string& message, ControllerOutputs& out) {
  contingencies_.push_back({now, drone, kind, message});
  out.notices.push_back((drone.empty() ? "" : drone + ": ") + kind + ": " + message);
  out.status_changed = true;
}

void MissionController::set_state(MissionState s, std::string message, ControllerOutputs& out) {
  if (s == state_ && message == message_) return;
  state_ = s;
  message_ = std::move(message);
  out.status_changed = true;
}

void MissionController::start(double now, ControllerOutputs& out) {
  started_at_ = now;
  for (auto p : plan_.plans) {
    p.stamp = now;
    drones_[p.drone_id].plan_sent_at = now;
    last_sent_[p.drone_id] = p;
    out.plans.push_back(std::move(p));
  }
  set_state(MissionState::Running, "plans sent to " + std::to_string(plan_.plans.size()) + " drones", out);
}

void MissionController::begin_recovery(double now, double window) {
  recovering_ = true;
  recover_by_ = now + window;
  actions_.clear();
  flown_.clear();
  state_ = MissionState::Planned;
  message_ = fmt::format("restarted at t={:.1f} s: learning the mission under way from the drones", now);
}

void MissionController::on_flown_plan(const DronePlan& plan, double now) {
  (void)now;
  if (!recovering_ || drones_.count(plan.drone_id) == 0 || plan.mission_id != mission_.id) return;
  heard_plans_[plan.drone_id] = plan;
}

bool MissionController::every_drone_heard() const {
  return std::all_of(drones_.begin(), drones_.end(), [&](const auto& kv) {
    const auto& d = kv.second;
    return d.has_status && (d.revision == 0 || heard_plans_.count(kv.first) > 0);
  });
}

void MissionController::recover(double now, ControllerOutputs& out) {
  recovering_ = false;
  if (heard_plans_.empty()) {
    for (const auto& p : plan_.plans) {
      for (const auto& a : flown_.send(p, -1)) actions_.try_emplace({p.drone_id, a.index}, pending(p.drone_id, a));
    }
    start(now, out);
    record(now, "", "ground-restarted", "no drone flies a plan yet: the plans were sent", out);
    return;
  }
  started_at_ = now;
  std::string flying;
  for (const auto& [id, p] : heard_plans_) {
    auto& d = drones_.at(id);
    d.plan_sent_at = p.stamp;
    started_at_ = std::min(started_at_, p.stamp);
    revision_ = std::max(revision_, p.revision);
    last_sent_[id] = p;
    flown_.adopt(id, p.actions);
    for (const auto& a : p.actions) actions_.try_emplace({id, a.index}, pending(id, a));
    flying += fmt::format("{}{} at action {} of {} (revision {})", flying.empty() ? "" : ", ", id, d.current_action,
                          p.actions.size(), p.revision);
  }
  for (const auto& [id, d] : drones_) {
    if (d.has_status && heard_plans_.count(id) == 0) {
      needs_plan_.insert(id);
      replan_due_ = id + " flies no plan";
    }
  }
  std::string events;
  for (const auto& e : raised_) {
    out.events.push_back(e);  // again, with their first times: the old writer took them along
    events += fmt::format("{}{} (t={:.1f})", events.empty() ? "" : ", ", e.id, e.time);
  }
  heard_plans_.clear();
  set_state(MissionState::Running, "taken up under way: " + flying, out);
  record(now, "", "ground-restarted",
         "took the mission up from the drones: " + flying + "; events " + (events.empty() ? "none" : events), out);
}

void MissionController::raise(const std::string& id, double time, EventSource source, ControllerOutputs& out) {
  const MissionEvent e{id, time, source};
  raised_.push_back(e);
  out.events.push_back(e);
  out.status_changed = true;
}

void MissionController::request_event(const MissionEvent& request, const std::string& requester, double now,
                                      ControllerOutputs& out) {
  const std::string& event_id = request.id;
  const EventSpec* spec = mission_.event(event_id);
  if (spec == nullptr) {
    out.notices.push_back("event request '" + event_id + "' from " + requester +
                          " refused: the mission has no such event");
    return;
  }
  if (request.source == EventSource::Auto && !spec->automatic) {
    out.notices.push_back("auto event request '" + event_id + "' from " + requester +
                          " refused: the mission triggers it manually");
    return;
  }
  const auto it = std::find_if(raised_.begin(), raised_.end(), [&](const MissionEvent& e) { return e.id == event_id; });
  if (it != raised_.end()) {
    out.notices.push_back("event '" + event_id + "' was already raised at t=" + std::to_string(it->time) +
                          ": not raised again");
    return;
  }
  const bool automatic = request.source == EventSource::Auto;
  // A detector's event happened when it says (the drones that hear of it late start late, and say so).
  const double time =
      automatic && std::isfinite(request.time) ? std::min(request.time, now) : now + settings_.event_lead;
  raise(event_id, time, automatic ? EventSource::Auto : EventSource::Manual, out);
}

void MissionController::on_scheduler_status(const SchedulerReport& r, double now, ControllerOutputs& out) {
  auto it = drones_.find(r.drone);
  if (it == drones_.end()) return;  // not a drone of this mission
  auto& d = it->second;
  if (!d.has_status || d.scheduler != r.state || d.reason != r.reason) out.status_changed = true;
  const bool new_emergency = r.state == SchedulerState::Emergency && d.scheduler != SchedulerState::Emergency;
  const bool new_start = r.started_at != d.started_at;
  d.has_status = true;
  d.scheduler = r.state;
  d.reason = r.reason;
  d.current_action = r.current_action;
  d.revision = r.revision;
  d.started_at = r.started_at;
  d.last_seen = now;
  if (recovering_) {
    for (const auto& e : r.events) {
      const bool known =
          std::any_of(raised_.begin(), raised_.end(), [&](const MissionEvent& x) { return x.id == e.id; });
      if (!known) raised_.push_back(e);
    }
    return;
  }
  if (d.lost) {
    d.lost = false;
    record(now, r.drone, "rejoined", "its scheduler reports again (" + std::string(cf::to_string(r.state)) + ")", out);
    replan_due_ = r.drone + " is back";
  }
  if (state_ != MissionState::Running) return;
  if (new_emergency) replan_due_ = r.drone + " in emergency (" + r.reason + ")";
  // It started after its plan was sent, so it does not fly it: a restart, or a stack that came up late.
  if (new_start && r.started_at > d.plan_sent_at) on_scheduler_restart(d, now, out);
}

void MissionController::on_scheduler_restart(DroneRecord& d, double now, ControllerOutputs& out) {
  const auto last = last_sent_.find(d.id);
  if (last == last_sent_.end()) return;  // this controller never gave it a plan: nothing to send again
  std::vector<std::string> interrupted;
  bool progressed = false;
  for (auto& [key, a] : actions_) {
    if (key.first != d.id || a.state == ActionState::Pending) continue;
    progressed = true;
    if (a.state == ActionState::Running || a.state == ActionState::WaitingEvent) {
      a.state = ActionState::Failed;
      a.reason = fmt::format("interrupted: {}'s scheduler restarted at t={:.1f} s", d.id, d.started_at);
      interrupted.push_back(a.id);
    }
  }
  if (!progressed && replan_due_) {  // a re-plan is coming anyway (it rejoined): it gets its plan from that
    needs_plan_.insert(d.id);
    return;
  }
  if (!progressed) {
    record(now, d.id, "restarted",
           fmt::format("its scheduler started at t={:.1f} s, after its plan: revision {} sent again", d.started_at,
                       last->second.revision),
           out);
    send(last->second, -1, now, out);
    return;
  }
  std::string what;
  for (const auto& id : interrupted) what += (what.empty() ? "" : ", ") + id;
  record(now, d.id, "restarted",
         fmt::format("its scheduler restarted at t={:.1f} s mid-mission{}: what is left is planned again", d.started_at,
                     what.empty() ? "" : " (" + what + " interrupted)"),
         out);
  needs_plan_.insert(d.id);
  replan_due_ = d.id + "'s scheduler restarted";
}

void MissionController::on_alarm(const AlarmReport& alarm, double now, ControllerOutputs& out) {
  if (alarm.source == kGroundSource) {  // the director's (cinefleet alarm, whose clock is not the mission's)
    record(now, alarm.target_drone, "ground-alarm",
           (alarm.target_drone.empty() ? "to every drone: " : "") + alarm.message, out);
    return;
  }
  if (drones_.count(alarm.source) == 0) return;  // not a drone of this mission
  record(std::isfinite(alarm.stamp) ? alarm.stamp : now, alarm.source, cf::to_string(alarm.kind), alarm.message, out);
}

bool MissionController::healthy(const DroneRecord& d) const {
  return d.has_status && !d.lost && d.state && d.scheduler != SchedulerState::Emergency;
}

bool MissionController::available(const DroneRecord& d) const {
  return healthy(d) && drones_out_.count(d.id) == 0;
}

std::vector<std::string> MissionController::shots_to_replan() const {
  std::vector<std::string> out;
  for (const auto& shot : mission_.shots) {
    if (shots_out_.count(shot.id) != 0) continue;
    bool done = false, flying = false, failed = false;
    for_each_record([&](const ActionReport& a) {
      if (a.kind != ActionKind::Shoot || a.id != shot.id) return;
      done = done || a.state == ActionState::Done;
      failed = failed || a.state == ActionState::Failed;  // interrupted: its moment has passed
      const bool active = a.state == ActionState::Running || a.state == ActionState::WaitingEvent;
      flying = flying || (active && healthy(drones_.at(a.drone)));  // a drone taken out finishes it
    });
    if (!done && !flying && !failed) out.push_back(shot.id);
  }
  return out;
}

void MissionController::send(DronePlan plan, long running, double now, ControllerOutputs& out) {
  const auto keep = static_cast<std::uint32_t>(running + 1);
  for (auto it = actions_.begin(); it != actions_.end();) {
    const bool ours = it->first.first == plan.drone_id;
    // A scheduler that starts over (restarted, or landed) numbers from 0 again: what it did before is
    // kept aside for the log. Actions not started are replaced either way.
    if (ours && running < 0 && it->second.state != ActionState::Pending) retired_.push_back(it->second);
    const bool replaced = ours && it->first.second >= keep && (running < 0 || it->second.state == ActionState::Pending);
    it = replaced ? actions_.erase(it) : std::next(it);
  }
  for (const auto& a : flown_.send(plan, running)) {
    if (a.index >= keep) actions_[{plan.drone_id, a.index}] = pending(plan.drone_id, a);
  }
  plan.stamp = now;
  drones_[plan.drone_id].plan_sent_at = now;
  needs_plan_.erase(plan.drone_id);
  last_sent_[plan.drone_id] = plan;
  out.plans.push_back(std::move(plan));
}

void MissionController::send_home(const std::string& drone, double now, ControllerOutputs& out, bool after_running) {
  const auto& d = drones_.at(drone);
  const bool running = after_running && d.scheduler == SchedulerState::Running && d.current_action >= 0 && !d.landed();
  const PlannedAction* current = running ? flown_.action(drone, d.current_action) : nullptr;
  const auto rec = actions_.find({drone, static_cast<std::uint32_t>(std::max(0L, d.current_action))});
  const double started = current != nullptr && rec != actions_.end() ? rec->second.start : -1.0;
  planner::ReplanRequest home;
  home.now = now;
  for (const auto& e : raised_) home.raised[e.id] = e.time;
  if (d.state) home.drones[drone] = free_from(mission_, drone, current, started, home.raised, *d.state, now);
  auto plan = planner::replan_mission(mission_, home, settings_.planner, ++revision_);
  if (plan && !plan->plans.empty()) {
    send(plan->plans.front(), current != nullptr ? d.current_action : -1, now, out);
    return;
  }
  DronePlan nothing;  // on the ground: nothing to fly
  nothing.drone_id = drone;
  nothing.mission_id = mission_.id;
  nothing.revision = revision_;
  nothing.origin = mission_.origin;
  send(nothing, -1, now, out);
}

void MissionController::notice_lost_drones(double now, ControllerOutputs& out) {
  const auto over = [](const DroneRecord& d) {
    return (d.scheduler == SchedulerState::Completed || d.scheduler == SchedulerState::Emergency) && d.landed();
  };
  // After the link came back, every drone has a full timeout to be heard again (their statuses queued
  // behind the outage arrive one by one).
  const auto heard = [&](const DroneRecord& d) { return std::max(d.last_seen, link_back_at_); };
  const auto silent = [&](const DroneRecord& d) {
    return d.has_status && !d.lost && !over(d) && now - heard(d) > settings_.drone_timeout;
  };
  // The drones that still talk. When none does, the link to all of them is down (the ground's own), not
  // every stack at once: nobody is given up, the plans stay, and each drone goes on with its own (its
  // scheduler's link-loss policy). A drone is lost only while others are still heard after it fell silent.
  double latest = -1e300;
  bool any_silent = false, all_silent = true;
  for (const auto& [id, d] : drones_) {
    if (!d.has_status || d.lost || over(d)) continue;
    latest = std::max(latest, d.last_seen);
    any_silent = any_silent || silent(d);
    all_silent = all_silent && silent(d);
  }
  if (any_silent && all_silent) {
    if (!link_down_) {
      link_lost_at_ = latest;
      record(now, "", "link-down",
             fmt::format("no drone heard for {:.1f} s: the ground's link is down; every plan kept", now - latest), out);
    }
    link_down_ = true;
    return;
  }
  if (link_down_) {
    link_down_ = false;
    link_back_at_ = now;
    record(now, "", "link-up", fmt::format("drones heard again after {:.1f} s of silence", now - link_lost_at_), out);
    return;
  }
  for (auto& [id, d] : drones_) {
    if (!silent(d) || latest - heard(d) <= 0.5 * settings_.drone_timeout) continue;
    d.lost = true;
    record(now, id, "lost",
           fmt::format("no scheduler status for {:.1f} s (the last at t={:.1f} s)", now - d.last_seen, d.last_seen),
           out);
    for (auto& [key, a] : actions_) {
      if (key.first != id) continue;
      // The action its last status named was running, whatever its own (maybe lagging) report says.
      const bool running = static_cast<long>(key.second) == d.current_action && a.state == ActionState::Pending;
      if (running || a.state == ActionState::Running || a.state == ActionState::WaitingEvent) {
        a.state = ActionState::Failed;
        a.reason = fmt::format("drone lost at t={:.1f} s", now);
      } else if (a.state == ActionState::Pending) {
        a.state = ActionState::Cancelled;
        a.reason = fmt::format("drone lost at t={:.1f} s", now);
      }
    }
    // A stack that comes back must not fly its old plan again: its plan becomes the way home.
    send_home(id, now, out);
    replan_due_ = id + " lost";
  }
}

void MissionController::replan(const std::string& why, double now, ControllerOutputs& out) {
  planner::ReplanRequest r;
  r.now = now;
  r.shots = shots_to_replan();
  for (const auto& e : raised_) r.raised[e.id] = e.time;
  for (const auto& shot : r.shots) {
    if (const auto t = flown_.planned_start(shot)) r.planned_start[shot] = *t;
  }
  for (const auto& [id, d] : drones_) {
    if (!available(d)) continue;
    const bool running = d.scheduler == SchedulerState::Running && d.current_action >= 0;
    const PlannedAction* current = running ? flown_.action(id, d.current_action) : nullptr;
    const auto rec = actions_.find({id, static_cast<std::uint32_t>(std::max(0L, d.current_action))});
    const double started = current != nullptr && rec != actions_.end() ? rec->second.start : -1.0;
    r.drones[id] = free_from(mission_, id, current, started, r.raised, *d.state, now);
  }
  if (r.shots.empty()) {
    const auto waiting = needs_plan_;
    for (const auto& id : waiting) send_home(id, now, out);
    send_home_stale({}, waiting, now, out);
    record(now, "", "re-planned", why + ": no shot is left to re-plan", out);
    return;
  }
  if (r.drones.empty()) {
    for (const auto& shot : r.shots) uncovered_[shot] = "no drone is left to fly it";
    record(now, "", "re-planned", why + ": no drone is left for " + std::to_string(r.shots.size()) + " shots", out);
    return;
  }
  auto plan = planner::replan_mission(mission_, r, settings_.planner, ++revision_);
  if (!plan) {
    record(now, "", "re-planned", why + ": planner failed: " + plan.error().message, out);
    return;
  }
  for (const auto& p : plan->plans) {
    const auto& d = drones_.at(p.drone_id);
    const bool running = d.scheduler == SchedulerState::Running && d.current_action >= 0 && !d.landed();
    send(p, running ? d.current_action : -1, now, out);
  }
  const auto waiting = needs_plan_;  // given no shot, and not airborne (the planner plans their way home)
  for (const auto& id : waiting) send_home(id, now, out);
  std::set<std::string> given;
  for (const auto& p : plan->plans) given.insert(p.drone_id);
  send_home_stale(given, waiting, now, out);
  std::string moved;
  for (const auto& shot : r.shots) {
    uncovered_.erase(shot);
    const auto it = plan->shot_drone.find(shot);
    if (it != plan->shot_drone.end()) moved += (moved.empty() ? "" : ", ") + shot + " -> " + it->second;
  }
  for (const auto& u : plan->uncovered) uncovered_[u.shot_id] = u.reason;
  planned_conflicts_.insert(planned_conflicts_.end(), plan->conflicts.begin(), plan->conflicts.end());
  std::string text = why + ": " + (moved.empty() ? "no shot could be placed" : moved);
  if (!plan->uncovered.empty()) text += "; " + std::to_string(plan->uncovered.size()) + " not covered";
  record(now, "", "re-planned", text + " (revision " + std::to_string(revision_) + ")", out);
}

// A drone given nothing new must not fly the shots its old plan still holds: they were planned again.
void MissionController::send_home_stale(const std::set<std::string>& given, const std::set<std::string>& sent_home,
                                        double now, ControllerOutputs& out) {
  for (const auto& [id, d] : drones_) {
    if (!available(d) || given.count(id) != 0 || sent_home.count(id) != 0) continue;
    const bool stale = std::any_of(actions_.begin(), actions_.end(), [&](const auto& kv) {
      return kv.first.first == id && kv.second.kind == ActionKind::Shoot && kv.second.state == ActionState::Pending;
    });
    if (stale) send_home(id, now, out, true);
  }
}

void MissionController::on_action_status(const ActionReport& record, double now, ControllerOutputs& out) {
  (void)now;
  if (drones_.count(record.drone) == 0) return;
  actions_[{record.drone, record.index}] = record;
  out.status_changed = true;
}

void MissionController::on_drone_state(const VehicleState& state, double now) {
  (void)now;  // liveness is the scheduler's status: telemetry alone does not fly a plan
  auto it = drones_.find(state.drone_id);
  if (it == drones_.end()) return;
  it->second.state = state;
}

void MissionController::tick(double now, ControllerOutputs& out) {
  if (recovering_ && (every_drone_heard() || now >= recover_by_)) recover(now, out);
  if (state_ != MissionState::Running) return;
  if (settings_.schedule_events) {
    const double lead = std::max(settings_.event_lead, settings_.scheduled_event_lead);
    for (const auto& e : mission_.events) {
      if (e.automatic || now + lead < e.expected_at) continue;
      const bool done =
          std::any_of(raised_.begin(), raised_.end(), [&](const MissionEvent& r) { return r.id == e.id; });
      if (!done) raise(e.id, std::max(e.expected_at, now + settings_.event_lead), EventSource::Scheduled, out);
    }
  }
  notice_lost_drones(now, out);
  if (replan_due_) {
    const std::string why = *replan_due_;
    replan_due_.reset();
    replan(why, now, out);
  }
  check_end(now, out);
}

void MissionController::check_end(double now, ControllerOutputs& out) {
  bool all_over = true;
  bool trouble = false;
  std::vector<std::string> lost;
  for (const auto& [id, d] : drones_) {
    if (d.lost) {
      lost.push_back(id);
      continue;
    }
    const bool finished =
        d.has_status && (d.scheduler == SchedulerState::Completed || d.scheduler == SchedulerState::Rejected ||
                         d.scheduler == SchedulerState::Emergency);
    all_over = all_over && finished && d.landed();
    trouble = trouble || d.scheduler == SchedulerState::Rejected || d.scheduler == SchedulerState::Emergency;
  }
  if (!all_over) return;
  std::set<std::string> done;
  for_each_record([&](const ActionReport& a) {
    if (a.kind == ActionKind::Shoot && a.state == ActionState::Done) done.insert(a.id);
  });
  std::size_t shots = 0;
  for (const auto& shot : mission_.shots) {
    if (shots_out_.count(shot.id) != 0 && done.count(shot.id) == 0) continue;
    shots += uncovered_.count(shot.id) == 0 || done.count(shot.id) > 0 ? 1 : 0;
  }
  ended_at_ = now;
  std::string summary = std::to_string(done.size()) + "/" + std::to_string(shots) + " shots done";
  const std::size_t out_of_it = shots_out_.size();
  if (shots + out_of_it < mission_.shots.size()) {
    summary += " (" + std::to_string(mission_.shots.size() - shots - out_of_it) + " more not covered by the plan)";
  }
  if (out_of_it > 0) summary += ", " + std::to_string(out_of_it) + " taken out by the director";
  if (lost.empty()) {
    summary += ", all drones landed";
  } else {
    std::string names;
    for (const auto& id : lost) names += (names.empty() ? "" : ", ") + id;
    summary += ", " + names + " lost, the others landed";
  }
  if (trouble || !lost.empty() || done.size() < shots) {
    set_state(MissionState::Failed, summary, out);
  } else {
    set_state(MissionState::Completed, summary, out);
  }
}

std::size_t MissionController::actions_done(const std::string& drone) const {
  return static_cast<std::size_t>(std::count_if(actions_.begin(), actions_.end(), [&](const auto& kv) {
    return kv.first.first == drone && kv.second.state == ActionState::Done;
  }));
}

std::size_t MissionController::actions_total(const std::string& drone) const {
  return static_cast<std::size_t>(
      std::count_if(actions_.begin(), actions_.end(), [&](const auto& kv) { return kv.first.first == drone; }));
}

nlohmann::json MissionController::log() const {
  using nlohmann::json;
  json j;
  j["mission"] = mission_.id;
  j["state"] = to_string(state_);
  j["message"] = message_;
  j["started_at"] = started_at_;
  j["ended_at"] = ended_at_;
  j["warnings"] = plan_.warnings;
  // The conflicts the plan left to avoidance, for the report to tell flown ones that were foreseen.
  j["planned_conflicts"] = planner::conflicts_json(planned_conflicts_);
  j["taken_out"] = json::array();
  for (const auto& [kind, taken] : {std::pair{"drone", &drones_out_}, std::pair{"shot", &shots_out_}}) {
    for (const auto& [id, t] : *taken)
      j["taken_out"].push_back({{"kind", kind}, {"id", id}, {"who", t.who}, {"time", t.time}});
  }
  j["uncovered"] = json::array();
  for (const auto& [shot, reason] : uncovered_) j["uncovered"].push_back({{"shot", shot}, {"reason", reason}});
  j["contingencies"] = json::array();
  for (const auto& c : contingencies_) {
    j["contingencies"].push_back({{"time", c.time}, {"drone", c.drone}, {"kind", c.kind}, {"message", c.message}});
  }
  j["events"] = json::array();
  for (const auto& e : raised_) {
    j["events"].push_back({{"id", e.id},
                           {"time", e.time},
                           {"source", e.source == EventSource::Manual ? "manual"
                                      : e.source == EventSource::Auto ? "auto"
                                                                      : "scheduled"}});
  }
  j["actions"] = json::array();
  for_each_record([&](const ActionReport& a) {
    j["actions"].push_back({{"drone", a.drone},
                            {"index", a.index},
                            {"id", a.id},
                            {"kind", cf::to_string(a.kind)},
                            {"state", cf::to_string(a.state)},
                            {"start", a.start},
                            {"end", a.end},
                            {"scheduled_start", a.scheduled_start},
                            {"lateness", a.lateness},
                            {"reason", a.reason}});
  });
  j["drones"] = json::array();
  for (const auto& [id, d] : drones_) {
    json dj = {{"id", id},
               {"scheduler", cf::to_string(d.scheduler)},
               {"reason", d.reason},
               {"landed", d.landed()},
               {"lost", d.lost}};
    if (d.state) {
      dj["battery"] = d.state->battery;
      dj["flight_state"] = cf::to_string(d.state->flight_state);
    }
    j["drones"].push_back(dj);
  }
  j["plans"] = json::array();
  for (const auto& p : plan_.plans) {
    json pj = {{"drone", p.drone_id}, {"actions", json::array()}};
    for (const auto& a : p.actions) {
      pj["actions"].push_back({{"index", a.index},
                               {"id", a.id},
                               {"kind", cf::to_string(a.kind)},
                               {"planned_start", a.planned_start},
                               {"planned_end", a.planned_end}});
    }
    j["plans"].push_back(pj);
  }
  return j;
}

}  // namespace cf::mission_controller
