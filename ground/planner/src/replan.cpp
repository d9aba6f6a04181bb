#include "cf/planner/replan.hpp"

#include <algorithm>
#include <set>

namespace cf::planner {
namespace {

// The event a chain of `after` shots hangs from (its first shot's), or empty.
const ShotSpec* chain_head(const Mission& mission, const ShotSpec& shot) {
  const ShotSpec* cur = &shot;
  for (std::size_t guard = 0; cur != nullptr && cur->start_event.empty() && guard <= mission.shots.size(); ++guard) {
    cur = mission.shot(cur->after);
  }
  return cur != nullptr && !cur->start_event.empty() ? cur : nullptr;
}

}  // namespace

Mission remaining_mission(const Mission& mission, const ReplanRequest& request) {
  Mission m = mission;
  const std::set<std::string> keep(request.shots.begin(), request.shots.end());
  m.shots.clear();
  for (const auto& shot : mission.shots) {
    if (keep.count(shot.id) == 0) continue;
    ShotSpec s = shot;
    if (!s.after.empty() && keep.count(s.after) == 0) {
      const ShotSpec* head = chain_head(mission, shot);
      const EventSpec* e = head != nullptr ? mission.event(head->start_event) : nullptr;
      const auto planned = request.planned_start.find(s.id);
      if (e != nullptr && planned != request.planned_start.end()) {
        s.start_event = e->id;
        s.start_delay = std::max(0.0, planned->second - e->expected_at);  // the plan's time, from the estimate
        s.after.clear();
      }
    }
    m.shots.push_back(s);
  }
  for (auto& e : m.events) {
    const auto it = request.raised.find(e.id);
    e.expected_at = it != request.raised.end() ? it->second : std::max(e.expected_at, request.now);
  }
  m.drones.clear();
  for (const auto& d : mission.drones) {
    const auto it = request.drones.find(d.id);
    if (it == request.drones.end()) continue;
    DroneSpec spec = d;
    if (!it->second.airborne) spec.home = it->second.position;  // it takes off from where it landed
    spec.battery = it->second.battery;
    m.drones.push_back(spec);
  }
  return m;
}

Result<MissionPlan> replan_mission(const Mission& mission, const ReplanRequest& request, PlannerSettings settings,
                                   std::uint32_t revision) {
  const Mission left = remaining_mission(mission, request);
  std::vector<DroneStart> starts;
  for (const auto& d : left.drones) starts.push_back(request.drones.at(d.id));
  settings.allow_partial = true;
  settings.start_tolerance = std::max(settings.start_tolerance, settings.arrival_margin);
  auto plan = plan_mission(left, settings, revision, starts);
  if (plan) return plan;
  // Nothing can be covered: the drones still get their way home, and every shot the reason.
  Mission none = left;
  none.shots.clear();
  auto fallback = plan_mission(none, settings, revision, starts);
  if (!fallback) return fallback.error();
  for (const auto& s : left.shots) fallback->uncovered.push_back({s.id, plan.error().message});
  return fallback;
}

}  // namespace cf::planner
