// The director's re-planning: a drone or a shot taken out of what is left (mission_controller.hpp).
#include "cf/mission_controller/mission_controller.hpp"

namespace cf::mission_controller {

std::string MissionController::take_out_drone(const std::string& drone, const std::string& who, double now,
                                              ControllerOutputs& out) {
  if (drones_.count(drone) == 0) return "the mission has no drone '" + drone + "'";
  if (drones_out_.count(drone) != 0) return drone + " was taken out already";
  if (state_ != MissionState::Running) return std::string("the mission is ") + to_string(state_) + ", not running";
  drones_out_[drone] = {who, now};
  record(now, drone, "taken-out",
         "by " + who + ": it flies the action it runs to its end, then home; its shots left go to the others", out);
  replan("the director took " + drone + " out", now, out);
  send_home(drone, now, out, true);
  return {};
}

std::string MissionController::take_out_shot(const std::string& shot, const std::string& who, double now,
                                             ControllerOutputs& out) {
  if (mission_.shot(shot) == nullptr) return "the mission has no shot '" + shot + "'";
  if (shots_out_.count(shot) != 0) return shot + " was taken out already";
  if (state_ != MissionState::Running) return std::string("the mission is ") + to_string(state_) + ", not running";
  std::string why_not;
  for_each_record([&](const ActionReport& a) {
    if (a.kind != ActionKind::Shoot || a.id != shot || !why_not.empty()) return;
    if (a.state == ActionState::Done) why_not = shot + " is done already";
    if (a.state == ActionState::Failed) why_not = shot + " failed already: " + a.reason;
    if (a.state == ActionState::Running)
      why_not = shot + " is running on " + a.drone + ": its drone flies it to its end (take the drone out, or " +
                "raise its alarm, to stop it)";
  });
  if (!why_not.empty()) return why_not;
  shots_out_[shot] = {who, now};
  uncovered_.erase(shot);
  record(now, "", "taken-out", "shot " + shot + " by " + who, out);
  replan("the director took " + shot + " out", now, out);
  return {};
}

}  // namespace cf::mission_controller
