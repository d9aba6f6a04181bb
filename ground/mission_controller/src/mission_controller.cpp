#include "cf/mission_controller/mission_controller.hpp"

#include <algorithm>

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

bool DroneRecord::landed() const {
  return state &&
         (state->flight_state == FlightState::LandedDisarmed || state->flight_state == FlightState::LandedArmed);
}

MissionController::MissionController(Mission mission, planner::MissionPlan plan, const ControllerSettings& settings)
    : mission_(std::move(mission)), plan_(std::move(plan)), settings_(settings) {
  for (const auto& d : mission_.drones) drones_[d.id].id = d.id;
  for (const auto& p : plan_.plans) {
    for (const auto& a : p.actions) {
      ActionReport r;
      r.drone = p.drone_id;
      r.index = a.index;
      r.id = a.id;
      r.kind = a.kind;
      actions_[{p.drone_id, a.index}] = r;
    }
  }
}

void MissionController::set_state(MissionState s, std::string message, ControllerOutputs& out) {
  if (s == state_ && message == message_) return;
  state_ = s;
  message_ = std::move(message);
  out.status_changed = true;
}

void MissionController::start(double now, ControllerOutputs& out) {
  started_at_ = now;
  out.plans = plan_.plans;
  set_state(MissionState::Running, "plans sent to " + std::to_string(plan_.plans.size()) + " drones", out);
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
  const double time = automatic && std::isfinite(request.time) ? std::min(request.time, now) : now;
  raise(event_id, time, automatic ? EventSource::Auto : EventSource::Manual, out);
}

void MissionController::on_scheduler_status(const std::string& drone, SchedulerState state, const std::string& reason,
                                            double now, ControllerOutputs& out) {
  auto it = drones_.find(drone);
  if (it == drones_.end()) return;  // not a drone of this mission
  auto& d = it->second;
  if (!d.has_status || d.scheduler != state || d.reason != reason) out.status_changed = true;
  d.has_status = true;
  d.scheduler = state;
  d.reason = reason;
  d.last_seen = now;
}

void MissionController::on_action_status(const ActionReport& record, double now, ControllerOutputs& out) {
  (void)now;
  if (drones_.count(record.drone) == 0) return;
  actions_[{record.drone, record.index}] = record;
  out.status_changed = true;
}

void MissionController::on_drone_state(const VehicleState& state, double now) {
  auto it = drones_.find(state.drone_id);
  if (it == drones_.end()) return;
  it->second.state = state;
  it->second.last_seen = now;
}

void MissionController::tick(double now, ControllerOutputs& out) {
  if (state_ != MissionState::Running) return;
  if (settings_.schedule_events) {
    for (const auto& e : mission_.events) {
      if (e.automatic || now < e.expected_at) continue;
      const bool done =
          std::any_of(raised_.begin(), raised_.end(), [&](const MissionEvent& r) { return r.id == e.id; });
      if (!done) raise(e.id, now, EventSource::Scheduled, out);
    }
  }
  bool all_over = true;
  bool trouble = false;
  for (const auto& [id, d] : drones_) {
    const bool finished =
        d.has_status && (d.scheduler == SchedulerState::Completed || d.scheduler == SchedulerState::Rejected ||
                         d.scheduler == SchedulerState::Emergency);
    all_over = all_over && finished && d.landed();
    trouble = trouble || d.scheduler == SchedulerState::Rejected || d.scheduler == SchedulerState::Emergency;
  }
  if (!all_over) return;
  std::size_t shots = 0, shots_done = 0;
  for (const auto& [key, a] : actions_) {
    if (a.kind != ActionKind::Shoot) continue;
    ++shots;
    if (a.state == ActionState::Done) ++shots_done;
  }
  ended_at_ = now;
  std::string summary = std::to_string(shots_done) + "/" + std::to_string(shots) + " shots done";
  if (!plan_.uncovered.empty()) {
    summary += " (" + std::to_string(plan_.uncovered.size()) + " more not covered by the plan)";
  }
  summary += ", all drones landed";
  if (trouble || shots_done < shots) {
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
  j["uncovered"] = json::array();
  for (const auto& u : plan_.uncovered) j["uncovered"].push_back({{"shot", u.shot_id}, {"reason", u.reason}});
  j["events"] = json::array();
  for (const auto& e : raised_) {
    j["events"].push_back({{"id", e.id},
                           {"time", e.time},
                           {"source", e.source == EventSource::Manual ? "manual"
                                      : e.source == EventSource::Auto ? "auto"
                                                                      : "scheduled"}});
  }
  j["actions"] = json::array();
  for (const auto& [key, a] : actions_) {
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
  }
  j["drones"] = json::array();
  for (const auto& [id, d] : drones_) {
    json dj = {{"id", id}, {"scheduler", cf::to_string(d.scheduler)}, {"reason", d.reason}, {"landed", d.landed()}};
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
