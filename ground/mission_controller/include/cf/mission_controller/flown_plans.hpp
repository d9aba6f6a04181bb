#pragma once
// What each drone's scheduler is flying, as the ground knows it: the plans it was sent, numbered the way
// the scheduler numbers them (a new plan follows the action it is running), and where and when each
// drone will be free of that action, for re-planning. Only an estimate: the schedulers' action reports
// stay the record of what happened.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/mission/plan.hpp"
#include "cf/planner/planner.hpp"

namespace cf::mission_controller {

class FlownPlans {
 public:
  // The drone is running action `running` (-1: none, the plan starts over): the new plan follows it.
  // Returns the actions as the scheduler will number them.
  const std::vector<PlannedAction>& send(const DronePlan& plan, long running);
  // What the drone's scheduler says it flies, numbered as it runs them (a controller that restarted).
  void adopt(const std::string& drone, std::vector<PlannedAction> actions) { actions_[drone] = std::move(actions); }
  void clear() { actions_.clear(); }
  [[nodiscard]] const PlannedAction* action(const std::string& drone, long index) const;
  // Where the shot was planned to start in the newest plan that holds it.
  [[nodiscard]] std::optional<double> planned_start(const std::string& shot) const;

 private:
  std::map<std::string, std::vector<PlannedAction>> actions_;
};

// Where and when a drone is free of the action it is running (the shot's end pose at its end, a go-to's
// last waypoint), what it will have left then; a landing or no action: where it is, now. `started`: when
// the running action really started (-1: not yet), `raised`: the events so far.
planner::DroneStart free_from(const Mission& mission, const std::string& drone, const PlannedAction* running,
                              double started, const std::map<std::string, double>& raised, const VehicleState& state,
                              double now);

}  // namespace cf::mission_controller
