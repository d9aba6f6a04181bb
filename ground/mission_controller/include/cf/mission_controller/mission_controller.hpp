#pragma once
// The ground's mission controller (paper section III.A): holds the mission and its plan, publishes the
// plans, raises each event once (from the director, or at its expected time in a scheduled demo run),
// follows every drone's scheduler and actions, and decides when the mission is over. When a drone reports
// an emergency or its stack goes silent (lost), the shots not started anywhere are re-planned on the drones
// left (replan.hpp), whose schedulers append them after the action they are running; a lost drone gets a
// plan home, so a stack that restarts does not fly its old shots, and once back it may take shots again.
// A scheduler that restarts is given what is left (what it was running is reported interrupted). A
// controller that restarts mid-mission sends nothing at first: it takes the mission up from what the
// drones say (the plans they fly, the events they heard, their actions' progress), then goes on.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/mission/plan.hpp"
#include "cf/mission_controller/flown_plans.hpp"
#include "cf/planner/planner.hpp"

namespace cf::mission_controller {

enum class MissionState { Loading, Planned, Running, Completed, Failed };
const char* to_string(MissionState s);

struct ControllerSettings {
  bool schedule_events = false;  // raise manual events at their expected_at (demo and test runs)
  // Mission s between sending an event the ground times (scheduled or the director's) and its time: every
  // drone has it before it takes effect, so their shots start together despite the link's delay.
  double event_lead = 0.0;
  // Mission s ahead an event the mission times (expected_at) is sent, at least event_lead: its time is
  // known in advance, so a longer lead costs nothing and outlasts several repairs of a lost sample.
  double scheduled_event_lead = 0.0;
  double drone_timeout = 1.5;        // s without scheduler status or telemetry: the drone's stack is lost
  planner::PlannerSettings planner;  // for re-planning
};

// Something that went wrong and what was done, for the report: an alarm a drone raised, a drone lost or
// back, a re-plan.
struct ContingencyRecord {
  double time = 0.0;
  std::string drone;
  std::string kind;  // an AlarmKind's name, "lost", "rejoined", "re-planned"
  std::string message;
};

struct DroneRecord {
  std::string id;
  bool has_status = false;
  SchedulerState scheduler = SchedulerState::Idle;
  std::string reason;
  std::optional<VehicleState> state;
  double last_seen = -1.0;
  long current_action = -1;
  std::uint32_t revision = 0;  // of the plan its scheduler flies (0: none)
  bool lost = false;
  double started_at = -1e300;    // its scheduler process's start
  double plan_sent_at = -1e300;  // the newest plan it was sent (a scheduler started after it ignores it)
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

  // Before start: the plan (and the planner's settings for re-plans) made again once the drones told how
  // long their vehicles take (their timing).
  void use_plan(planner::MissionPlan plan, const planner::PlannerSettings& planner);
  [[nodiscard]] const planner::PlannerSettings& planner_settings() const { return settings_.planner; }
  void start(double now, ControllerOutputs& out);
  // A controller started mid-mission: listen first (on_flown_plan and the statuses), send nothing; tick
  // takes the mission up once every drone is accounted for (its status, and its plan if it has one) or
  // `window` s have passed (a drone still silent then is handled as usual: lost, or late).
  void begin_recovery(double now, double window);
  [[nodiscard]] bool recovering() const { return recovering_; }
  // What a drone's scheduler flies (while recovering; the controller's own plans are the truth after).
  void on_flown_plan(const DronePlan& plan, double now);
  // A manual request raises its event now; the event detector's (auto) at the time the target reached
  // the point (never in the future). Either way once: a repeated request is refused with a notice.
  void request_event(const MissionEvent& request, const std::string& requester, double now, ControllerOutputs& out);
  void on_scheduler_status(const SchedulerReport& report, double now, ControllerOutputs& out);
  void on_alarm(const AlarmReport& alarm, double now, ControllerOutputs& out);
  void on_action_status(const ActionReport& record, double now, ControllerOutputs& out);
  void on_drone_state(const VehicleState& state, double now);
  // The director's re-planning. A drone taken out flies the action it runs to its end, then home, and
  // its shots left go to the others; a shot taken out is dropped from what is left (a running one is not:
  // its drone flies it to its end; take the drone out, or raise its alarm, to stop it). Either way the
  // controller re-plans what is left. Empty when done, else why not (and nothing changed).
  std::string take_out_drone(const std::string& drone, const std::string& who, double now, ControllerOutputs& out);
  std::string take_out_shot(const std::string& shot, const std::string& who, double now, ControllerOutputs& out);
  void tick(double now, ControllerOutputs& out);

  [[nodiscard]] MissionState state() const { return state_; }
  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] const std::map<std::string, DroneRecord>& drones() const { return drones_; }
  [[nodiscard]] std::size_t actions_done(const std::string& drone) const;
  [[nodiscard]] std::size_t actions_total(const std::string& drone) const;
  [[nodiscard]] const Mission& mission() const { return mission_; }
  [[nodiscard]] const std::vector<ContingencyRecord>& contingencies() const { return contingencies_; }
  // Everything the report needs, as JSON (written to the mission log).
  [[nodiscard]] nlohmann::json log() const;

 private:
  void raise(const std::string& id, double time, EventSource source, ControllerOutputs& out);
  void set_state(MissionState s, std::string message, ControllerOutputs& out);
  void notice_lost_drones(double now, ControllerOutputs& out);
  void replan(const std::string& why, double now, ControllerOutputs& out);
  void send(DronePlan plan, long running, double now, ControllerOutputs& out);
  // The way home (or, on the ground, an empty plan): for a drone that must not fly its old plan.
  // `after_running`: the drone flies the action it runs to its end first (a drone taken out).
  void send_home(const std::string& drone, double now, ControllerOutputs& out, bool after_running = false);
  void send_home_stale(const std::set<std::string>& given, const std::set<std::string>& sent_home, double now,
                       ControllerOutputs& out);
  void on_scheduler_restart(DroneRecord& d, double now, ControllerOutputs& out);
  [[nodiscard]] bool every_drone_heard() const;
  // Takes the mission up from what was heard (or starts it, if no drone flies a plan yet).
  void recover(double now, ControllerOutputs& out);
  void record(double now, const std::string& drone, const std::string& kind, const std::string& message,
              ControllerOutputs& out);
  // Healthy: flying what it was given. Available: healthy, and not taken out (it may be given shots).
  [[nodiscard]] bool healthy(const DroneRecord& d) const;
  [[nodiscard]] bool available(const DroneRecord& d) const;
  template <typename Fn>
  void for_each_record(Fn&& fn) const {
    for (const auto& a : retired_) fn(a);
    for (const auto& [key, a] : actions_) fn(a);
  }
  [[nodiscard]] std::vector<std::string> shots_to_replan() const;
  void check_end(double now, ControllerOutputs& out);
  Mission mission_;
  planner::MissionPlan plan_;
  std::vector<planner::PlannedConflict> planned_conflicts_;  // the plan's and each re-plan's
  ControllerSettings settings_;
  MissionState state_ = MissionState::Planned;
  std::string message_ = "plans ready, not sent yet";
  std::map<std::string, DroneRecord> drones_;
  std::map<std::pair<std::string, std::uint32_t>, ActionReport> actions_;
  std::vector<ActionReport> retired_;  // a drone's records from before its scheduler started over
  std::vector<MissionEvent> raised_;
  FlownPlans flown_;
  std::uint32_t revision_ = 1;
  std::map<std::string, std::string> uncovered_;  // shot id -> why no plan holds it now
  std::map<std::string, DronePlan> last_sent_;    // per drone
  std::map<std::string, DronePlan> heard_plans_;  // while recovering: what each scheduler flies
  std::set<std::string> needs_plan_;              // drones that must get a plan at the next re-plan
  bool recovering_ = false;
  double recover_by_ = 0.0;
  std::vector<ContingencyRecord> contingencies_;
  struct TakenOut {
    std::string who;
    double time = 0.0;
  };
  std::map<std::string, TakenOut> drones_out_;  // by the director
  std::map<std::string, TakenOut> shots_out_;
  std::optional<std::string> replan_due_;  // why the shots left must be planned again, at the next tick
  double started_at_ = -1.0;
  double ended_at_ = -1.0;
  bool link_down_ = false;        // every drone fell silent at once: the ground's own link, not their stacks
  double link_lost_at_ = 0.0;     // the last status before the silence
  double link_back_at_ = -1e300;  // when the first drone was heard again
};

}  // namespace cf::mission_controller
