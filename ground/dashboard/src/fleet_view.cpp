#include "cf/dashboard/fleet_view.hpp"

#include <algorithm>

#include "cf/planner/plan_json.hpp"

namespace cf::dashboard {
namespace {

using nlohmann::json;

constexpr std::size_t kAlarmsKept = 100;
constexpr double kTrailSpacing = 1.0;        // m between two points of a flown path
constexpr std::size_t kTrailPoints = 20000;  // a drone's flown path kept: hours of flight

json xyz(const Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json points(const std::vector<Vec3>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back(xyz(p));
  return a;
}

const char* source_name(EventSource s) {
  return s == EventSource::Manual ? "manual" : s == EventSource::Auto ? "auto" : "scheduled";
}

}  // namespace

FleetView::FleetView(const Mission& mission) : mission_(mission) {}

void FleetView::touch(const char* section) {
  changed_at_[section] = ++revision_;
}

void FleetView::on_drone_state(const VehicleState& s) {
  drones_[s.drone_id] = s;
  auto& trail = trails_[s.drone_id];
  if (trail.empty() || (trail.back() - s.position).norm() >= kTrailSpacing) {
    if (trail.size() >= kTrailPoints) trail.erase(trail.begin(), trail.begin() + kTrailPoints / 10);
    trail.push_back(s.position);
    touch("trails");
  }
  touch("drones");
}

void FleetView::on_scheduler(const SchedulerReport& r) {
  schedulers_[r.drone] = r;
  touch("drones");
}

void FleetView::on_action(const ActionReport& a) {
  actions_[a.drone][a.index] = a;
  touch("actions");
  touch("drones");  // the current action's state
}

void FleetView::on_plan(const DronePlan& p) {
  const auto it = plans_.find(p.drone_id);
  if (it != plans_.end() && it->second.revision > p.revision) return;  // an older plan, late
  if (it == plans_.end() || it->second.revision != p.revision) actions_.erase(p.drone_id);
  plans_[p.drone_id] = p;
  touch("plans");
  touch("actions");
}

void FleetView::on_event(const MissionEvent& e) {
  const bool known = std::any_of(events_.begin(), events_.end(), [&](const MissionEvent& x) { return x.id == e.id; });
  if (known) return;  // the same event heard again (a late joiner's history)
  events_.push_back(e);
  touch("events");
}

void FleetView::on_mission(const std::string& state, const std::string& message, double stamp) {
  const bool changed = state != mission_state_ || message != mission_message_;
  mission_state_ = state;
  mission_message_ = message;
  mission_stamp_ = stamp;
  if (changed) touch("events");  // which events are raisable depends on it
  touch("mission");
}

void FleetView::on_alarm(const AlarmReport& a) {
  alarms_.push_back(a);
  if (alarms_.size() > kAlarmsKept) alarms_.pop_front();
  touch("alarms");
}

void FleetView::on_contingencies(const json& records) {
  if (!records.is_array()) return;
  json kept = json::array();
  const std::size_t from = records.size() > kAlarmsKept ? records.size() - kAlarmsKept : 0;
  for (std::size_t i = from; i < records.size(); ++i) {
    const auto& r = records[i];
    if (!r.is_object()) continue;
    kept.push_back({{"time", r.value("time", 0.0)},
                    {"drone", r.value("drone", "")},
                    {"kind", r.value("kind", "")},
                    {"message", r.value("message", "")}});
  }
  if (kept == contingencies_) return;
  contingencies_ = std::move(kept);
  touch("contingencies");
}

void FleetView::on_target(const TargetEstimateView& t) {
  targets_[t.target + "@" + t.estimator] = t;
  touch("targets");
}

void FleetView::on_conflict(const ConflictView& c) {
  auto key = std::minmax(c.drone, c.other);
  conflicts_[{key.first, key.second}] = c;
  touch("conflicts");
}

void FleetView::on_hand(const std::string& drone, const std::optional<HandView>& hand) {
  if (hand) {
    hands_[drone] = *hand;
  } else {
    hands_.erase(drone);
  }
  touch("hands");
}

const HandView* FleetView::hand(const std::string& drone) const {
  const auto it = hands_.find(drone);
  return it == hands_.end() ? nullptr : &it->second;
}

std::string FleetView::why_not_taken_out(const std::string& kind, const std::string& id) const {
  if (kind == "drone" && mission_.drone(id) == nullptr) return "the mission has no drone '" + id + "'";
  if (kind == "shot" && mission_.shot(id) == nullptr) return "the mission has no shot '" + id + "'";
  for (const auto& t : taken_out_) {
    if (t["kind"] == kind && t["id"] == id) return id + " was taken out already";
  }
  if (mission_state_ != "running") return "the mission is " + mission_state_ + ", not running";
  if (kind != "shot") return {};
  for (const auto& [drone, actions] : actions_) {
    for (const auto& [index, a] : actions) {
      if (a.kind != ActionKind::Shoot || a.id != id) continue;
      if (a.state == ActionState::Done) return id + " is done already";
      if (a.state == ActionState::Failed) return id + " failed already";
      if (a.state == ActionState::Running)
        return id + " is running on " + drone + ": its drone flies it to its end (take the drone out, or raise its " +
               "alarm, to stop it)";
    }
  }
  return {};
}

void FleetView::on_taken_out(const std::string& kind, const std::string& id, const std::string& who, double stamp) {
  taken_out_.push_back({{"kind", kind}, {"id", id}, {"who", who}, {"stamp", stamp}});
  touch("taken_out");
}

bool FleetView::has_drone(const std::string& id) const {
  return mission_.drone(id) != nullptr;
}

std::string FleetView::why_not_raisable(const std::string& event) const {
  const EventSpec* spec = mission_.event(event);
  if (spec == nullptr) return "the mission has no event '" + event + "'";
  if (spec->automatic) return event + " is raised by the event detector (when: target), not by hand";
  const auto raised =
      std::find_if(events_.begin(), events_.end(), [&](const MissionEvent& e) { return e.id == event; });
  if (raised != events_.end()) return event + " was raised already, at t=" + std::to_string(raised->time) + " s";
  if (mission_state_ != "running") return "the mission is " + mission_state_ + ", not running";
  return {};
}

std::vector<std::string> FleetView::raisable_events() const {
  std::vector<std::string> out;
  for (const auto& e : mission_.events) {
    if (why_not_raisable(e.id).empty()) out.push_back(e.id);
  }
  return out;
}

json FleetView::section(const std::string& name) const {
  json j = json::object();
  if (name == "mission") {
    j = {{"id", mission_.id}, {"state", mission_state_}, {"message", mission_message_}, {"stamp", mission_stamp_}};
  } else if (name == "drones") {
    for (const auto& [id, s] : drones_) {
      json d = {{"position", xyz(s.position)},
                {"velocity", xyz(s.velocity)},
                {"yaw", s.yaw},
                {"battery", s.battery},
                {"flight_state", to_string(s.flight_state)},
                {"role", to_string(s.role)},
                {"stamp", s.stamp}};
      if (const auto sch = schedulers_.find(id); sch != schedulers_.end()) {
        d["scheduler"] = to_string(sch->second.state);
        d["scheduler_reason"] = sch->second.reason;
        d["current_action"] = sch->second.current_action;
        const auto acts = actions_.find(id);
        if (sch->second.current_action >= 0 && acts != actions_.end()) {
          const auto a = acts->second.find(static_cast<std::uint32_t>(sch->second.current_action));
          if (a != acts->second.end()) d["action"] = {{"id", a->second.id}, {"state", to_string(a->second.state)}};
        }
      }
      j[id] = d;
    }
  } else if (name == "targets") {
    for (const auto& [key, t] : targets_) {
      j[key] = {{"target", t.target},
                {"estimator", t.estimator},
                {"position", xyz(t.position)},
                {"velocity", xyz(t.velocity)},
                {"sigma", t.sigma},
                {"stale", t.stale},
                {"stamp", t.stamp}};
    }
  } else if (name == "plans") {
    for (const auto& [id, p] : plans_) j[id] = planner::drone_plan_json(p);
  } else if (name == "actions") {
    for (const auto& [drone, by_index] : actions_) {
      json list = json::array();
      for (const auto& [index, a] : by_index) {
        list.push_back({{"index", index},
                        {"id", a.id},
                        {"kind", to_string(a.kind)},
                        {"state", to_string(a.state)},
                        {"start", a.start},
                        {"end", a.end},
                        {"reason", a.reason}});
      }
      j[drone] = list;
    }
  } else if (name == "events") {
    json raised = json::array();
    for (const auto& e : events_) raised.push_back({{"id", e.id}, {"time", e.time}, {"source", source_name(e.source)}});
    j = {{"raised", raised}, {"raisable", raisable_events()}};
  } else if (name == "alarms") {
    j = json::array();
    for (const auto& a : alarms_) {
      j.push_back({{"source", a.source},
                   {"kind", to_string(a.kind)},
                   {"target_drone", a.target_drone},
                   {"message", a.message},
                   {"stamp", a.stamp}});
    }
  } else if (name == "conflicts") {
    j = json::array();
    for (const auto& [pair, c] : conflicts_) {
      j.push_back({{"drones", {pair.first, pair.second}},
                   {"active", c.active},
                   {"enforced", c.enforced},
                   {"distance", c.distance},
                   {"stamp", c.stamp}});
    }
  } else if (name == "contingencies") {
    j = contingencies_;
  } else if (name == "taken_out") {
    j = json::array();
    for (const auto& t : taken_out_) j.push_back(t);
  } else if (name == "hands") {
    for (const auto& [id, h] : hands_)
      j[id] = {{"who", h.who}, {"since", h.since}, {"zoom", h.zoom}, {"autofocus", h.autofocus}};
  } else if (name == "trails") {
    for (const auto& [id, t] : trails_) j[id] = points(t);
  }
  return j;
}

json FleetView::changes_since(std::uint64_t since) const {
  json sections = json::object();
  if (since == 0) sections["map"] = mission_map(mission_);
  for (const char* name : {"mission", "drones", "targets", "plans", "actions", "events", "alarms", "conflicts",
                           "contingencies", "hands", "taken_out"}) {
    const auto at = changed_at_.find(name);
    const bool changed = at != changed_at_.end() && at->second > since;
    if (since == 0 || changed) sections[name] = section(name);
  }
  // The flown paths whole only to a new client: it extends them from the drones' positions after (sent
  // whole at every step, they were most of the dashboard's work: 20 drones' paths, 50 times a second).
  if (since == 0) sections["trails"] = section("trails");
  return {{"revision", revision_}, {"sections", sections}};
}

json mission_map(const Mission& mission) {
  json zones = json::array();
  for (const auto& z : mission.map.no_fly_zones) {
    zones.push_back({{"id", z.id}, {"polygon", points(z.polygon)}, {"floor", z.floor}, {"ceiling", z.ceiling}});
  }
  json sites = json::array();
  for (const auto& s : mission.map.landing_sites) sites.push_back({{"id", s.id}, {"position", xyz(s.position)}});
  json drones = json::array();
  for (const auto& d : mission.drones) drones.push_back({{"id", d.id}, {"home", xyz(d.home)}});
  json targets = json::array();
  for (const auto& t : mission.targets) targets.push_back({{"id", t.id}, {"route", points(t.route)}});
  json events = json::array();
  for (const auto& e : mission.events) {
    events.push_back({{"id", e.id}, {"expected_at", e.expected_at}, {"automatic", e.automatic}});
  }
  json shots = json::array();
  for (const auto& s : mission.shots) {
    shots.push_back({{"id", s.id},
                     {"type", to_string(s.type)},
                     {"drone", s.drone},
                     {"start_event", s.start_event},
                     {"after", s.after},
                     {"start_delay", s.start_delay},
                     {"duration", s.duration},
                     {"rt_path", points(s.rt_path)},
                     {"rt_path_given", s.rt_path_given}});
  }
  return {{"id", mission.id},
          {"description", mission.description},
          {"origin", {{"lat", mission.origin.lat}, {"lon", mission.origin.lon}, {"alt", mission.origin.alt}}},
          {"geofence", points(mission.map.geofence)},
          {"no_fly_zones", zones},
          {"landing_sites", sites},
          {"drones", drones},
          {"targets", targets},
          {"events", events},
          {"shots", shots}};
}

}  // namespace cf::dashboard
