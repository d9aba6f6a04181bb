#pragma once
// The ground's mission controller (paper section III.A): holds the mission and its plan, publishes the
// plans, raises each event once (from the director, or at its expected time in a scheduled demo run),
// follows every drone's scheduler and actions, and decides when the mission is over.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/mission.hpp"
#include "cf/common/plan.hpp"
#include "cf/planner/planner.hpp"

namespace cf::mission_controller {

enum class MissionState { Loading, Planned, Running, Completed, Failed };
const char* to_string(MissionState s);

struct ControllerSettings {
  bool schedule_events = false;  // raise manual events at their expected_at (demo and test runs)
};

struct DroneRecord {
  std::string id;
  bool has_status = false;
  SchedulerState scheduler = SchedulerState::Idle;
  std::string reason;
  std::optional<VehicleState> state;
  double last_seen = -1.0;
  [[nodiscard]] bool landed() const;
};

struct ControllerOutputs {
  std::vector<DronePlan> plans;
  std::vector<MissionEvent> events;
  bool status_changed = false;
  std::vector<std::string> notices;  // what the operator should read (rejected requests, ...)
};

class MissionController {
 public:
  MissionController(Mission mission, planner::MissionPlan plan, const ControllerSettings& settings);

  void start(double now, ControllerOutputs& out);
  // A manual request raises its event now; the event detector's (auto) at the time the target reached
  // the point (never in the future). Either way once: a repeated request is refused with a notice.
  void request_event(const MissionEvent& request, const std::string& requester, double now, ControllerOutputs& out);
  void on_scheduler_status(const std::string& drone, SchedulerState state, const std::string& reason, double now,
                           ControllerOutputs& out);
  void on_action_status(const ActionReport& record, double now, ControllerOutputs& out);
  void on_drone_state(const VehicleState& state, double now);
  void tick(double now, ControllerOutputs& out);

  [[nodiscard]] MissionState state() const { return state_; }
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] const std::map<std::string, DroneRecord>& drones() const { return drones_; }
  [[nodiscard]] std::size_t actions_done(const std::string& drone) const;
  [[nodiscard]] std::size_t actions_total(const std::string& drone) const;
  [[nodiscard]] const Mission& mission() const { return mission_; }
  // Everything the report needs, as JSON (written to the mission log).
  [[nodiscard]] nlohmann::json log() const;

 private:
  void raise(const std::string& id, double time, EventSource source, ControllerOutputs& out);
  void set_state(MissionState s, std::string message, ControllerOutputs& out);
  Mission mission_;
  planner::MissionPlan plan_;
  ControllerSettings settings_;
  MissionState state_ = MissionState::Planned;
  std::string message_ = "plans ready, not sent yet";
  std::map<std::string, DroneRecord> drones_;
  std::map<std::pair<std::string, std::uint32_t>, ActionReport> actions_;
  std::vector<MissionEvent> raised_;
  double started_at_ = -1.0;
  double ended_at_ = -1.0;
};

}  // namespace cf::mission_controller
