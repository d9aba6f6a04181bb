#include "cf/mission_controller/flown_plans.hpp"

#include <algorithm>

namespace cf::mission_controller {

const std::vector<PlannedAction>& FlownPlans::send(const DronePlan& plan, long running) {
  auto& flown = actions_[plan.drone_id];
  const auto keep = running >= 0 ? std::min(flown.size(), static_cast<std::size_t>(running) + 1) : 0;
  flown.resize(keep);
  for (PlannedAction a : plan.actions) {
    a.index = static_cast<std::uint32_t>(flown.size());
    flown.push_back(a);
  }
  return flown;
}

const PlannedAction* FlownPlans::action(const std::string& drone, long index) const {
  const auto it = actions_.find(drone);
  if (it == actions_.end() || index < 0 || static_cast<std::size_t>(index) >= it->second.size()) return nullptr;
  return &it->second[static_cast<std::size_t>(index)];
}

std::optional<double> FlownPlans::planned_start(const std::string& shot) const {
  std::optional<double> out;
  for (const auto& [drone, actions] : actions_) {
    for (const auto& a : actions) {
      if (a.kind == ActionKind::Shoot && a.id == shot) out = a.planned_start;
    }
  }
  return out;
}

planner::DroneStart free_from(const Mission& mission, const std::string& drone, const PlannedAction* running,
                              double started, const std::map<std::string, double>& raised, const VehicleState& state,
                              double now) {
  const bool landed = on_ground(state.flight_state);
  planner::DroneStart d{state.position, now, !landed, state.battery};
  const DroneSpec* spec = mission.drone(drone);
  if (landed || running == nullptr || spec == nullptr) return d;
  double end = now;
  switch (running->kind) {
    case ActionKind::Shoot: {
      double start = started >= 0 ? started : running->planned_start;
      if (started < 0 && !running->shot.start_event.empty()) {
        const auto e = raised.find(running->shot.start_event);
        if (e != raised.end()) start = e->second + running->shot.start_delay;
      }
      end = std::max(now, start + running->shot.duration);
      d.position = planner::shot_pose(running->shot, mission, start, running->shot.duration).position;
      break;
    }
    case ActionKind::TakeOff:
    case ActionKind::GoTo:
      end = std::max(now, running->planned_end);
      if (!running->navigation.waypoints.empty()) d.position = running->navigation.waypoints.back();
      break;
    case ActionKind::Land:
      end = std::max(now, running->planned_end);
      d.airborne = false;
      d.position = Vec3(state.position.x(), state.position.y(), spec->home.z());
      break;
  }
  d.time = end;
  d.battery = std::max(0.0, state.battery - (end - now) / spec->endurance);
  return d;
}

}  // namespace cf::mission_controller
