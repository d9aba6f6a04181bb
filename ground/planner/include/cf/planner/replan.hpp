#pragma once
// Re-planning in flight (paper section III.A): when a drone reports an emergency or disappears, the shots
// not yet started anywhere are planned again on the drones still available, each from where it will be
// when the action it is flying ends (its new actions follow that one) or from where it landed.
#include <map>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/result.hpp"
#include "cf/planner/planner.hpp"

namespace cf::planner {

struct ReplanRequest {
  double now = 0.0;
  std::vector<std::string> shots;               // the shots to plan again
  std::map<std::string, double> planned_start;  // shot id -> its start in the plan it was in
  std::map<std::string, double> raised;         // events raised so far: id -> mission time it happened
  std::map<std::string, DroneStart> drones;     // the drones it may use, and where each is free
};

// The mission that is left: those shots on those drones, the raised events at their real times and the
// others not before `now`. A shot whose `after` predecessor is not among them (it is done, or flying)
// keeps the time it had: it becomes a shot on its chain's event with the delay that gives that time.
Mission remaining_mission(const Mission& mission, const ReplanRequest& request);

// Plans what is left, as many shots as can be covered (the rest reported uncovered), arrivals allowed to
// spend the arrival margin (running actions' ends are estimates). Every airborne drone gets a plan, if only
// the way home.
Result<MissionPlan> replan_mission(const Mission& mission, const ReplanRequest& request, PlannerSettings settings,
                                   std::uint32_t revision);

}  // namespace cf::planner
