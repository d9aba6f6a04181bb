#pragma once
// The on-board scheduler (paper section IV.A): runs the drone's action list in order. A shot started by an
// event is prepared at its start pose, waits there, and starts at event time + delay (not at reception, so
// drones start together); a late event starts the shot at once and the lateness is reported. Events are
// idempotent. Nothing moves until a valid plan is held and the vehicle is healthy; a plan that fails
// validation is rejected and never moves the drone. A contingency in flight (contingency_monitor.hpp, a
// non-finite command from the executor, an alarm from the ground) abandons the plan: the running action is
// reported interrupted, the rest cancelled, an alarm says why and what it does, and the drone flies its
// safe way to the closest reachable landing site and lands (where it is, without a position).
// A plan the ground sent before this scheduler started was meant for the stack that ran before (which
// may have flown part of it): it is not flown. The scheduler waits for the ground's plan of what is left
// (the ground sends one when its status shows the new start), and lands per policy if none comes.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/mission/plan.hpp"
#include "cf/common/result.hpp"
#include "cf/scheduler/contingency_monitor.hpp"

namespace cf::scheduler {

// A scheduler started in flight (a restart): wait for the ground's plan of what is left, or land at once.
enum class RestartPolicy { Resume, Land };
Result<RestartPolicy> parse_restart_policy(const std::string& text);

struct SchedulerSettings {
  double min_battery = 0.2;
  double state_timeout = 1.0;
  ContingencySettings contingency;
  RestartPolicy restart_policy = RestartPolicy::Resume;
  double plan_wait = 10.0;  // s a scheduler started in flight waits for a fresh plan before it lands
};

struct SchedulerOutputs {
  std::vector<ExecutorOrder> orders;
  std::vector<ActionReport> actions;  // actions whose progress changed
  std::vector<AlarmReport> alarms;    // contingencies, for the ground
  bool status_changed = false;
  bool flown_changed = false;  // the action list changed (flown_plan())
};

// Checks a plan before it may move the drone; the reason names the action and what is wrong.
Status validate_plan(const DronePlan& plan);

class Scheduler {
 public:
  // `started_at`: mission time this process started (plans sent before it are not flown).
  Scheduler(std::string drone_id, const SchedulerSettings& settings, double started_at = -1e300);

  void on_plan(const DronePlan& plan, double now, SchedulerOutputs& out);
  // Each event triggers once: a copy that comes again (another time, another order) changes nothing.
  void on_event(const MissionEvent& event, double now, SchedulerOutputs& out);
  // When an event happened, if it has.
  [[nodiscard]] std::optional<double> event_time(const std::string& id) const {
    const auto it = events_.find(id);
    return it == events_.end() ? std::nullopt : std::optional<double>(it->second.time);
  }
  void on_executor_report(const ExecutorReport& report, double now, SchedulerOutputs& out);
  void on_vehicle_state(const VehicleState& state, double now);
  // The ground's mission status (or anything else from it): the link is alive.
  void on_ground_contact(double now);
  void on_alarm(const AlarmReport& alarm, double now, SchedulerOutputs& out);
  void tick(double now, SchedulerOutputs& out);

  [[nodiscard]] SchedulerState state() const { return state_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }
  [[nodiscard]] std::uint32_t revision() const { return revision_; }
  [[nodiscard]] long current_action() const { return current_; }
  [[nodiscard]] const std::vector<ActionReport>& progress() const { return progress_; }
  [[nodiscard]] const std::string& drone_id() const { return drone_id_; }
  // What it reports of itself, and the action list it flies, numbered as it runs them.
  [[nodiscard]] SchedulerReport report() const;
  [[nodiscard]] DronePlan flown_plan() const;

 private:
  [[nodiscard]] std::string health_problem(double now) const;
  [[nodiscard]] bool airborne() const;
  // Started in flight with only a plan meant for the stack before: land per policy.
  void check_restart(double now, SchedulerOutputs& out);
  void watch(double now, SchedulerOutputs& out);
  void on_link_lost(double now, SchedulerOutputs& out);
  void on_link_back(double now, SchedulerOutputs& out);
  void watch_vehicle(double now, SchedulerOutputs& out);
  void emergency(AlarmKind kind, const std::string& why, double now, SchedulerOutputs& out);
  // The running action ends as failed with `why` (unless it is left to finish), every later one is cancelled.
  void abandon_plan(const std::string& why, double now, SchedulerOutputs& out, bool interrupt_current = true);
  // Appends a go-to along `route` (if any) and a landing, and starts them.
  void fly_emergency_landing(std::vector<Vec3> route, double now, SchedulerOutputs& out);
  // Adds an action at the end of the list, numbered after the others; returns its (pending) record.
  const ActionReport& append(PlannedAction a);
  // The scheduler's state and an alarm to the ground, both saying `decision`.
  void declare_emergency(AlarmKind kind, const std::string& decision, double now, SchedulerOutputs& out);
  void alarm(AlarmKind kind, const std::string& message, double now, SchedulerOutputs& out);
  void start(std::size_t i, double now, SchedulerOutputs& out);
  // `late_because`: what a start after `scheduled` is reported as (the event came late, or the drone).
  void start_shot(std::size_t i, double scheduled, double now, SchedulerOutputs& out,
                  const char* late_because = "event arrived late");
  void finish(SchedulerOutputs& out);
  void order(ExecutorOrderKind kind, std::size_t i, double start_time, SchedulerOutputs& out);
  void set_state(SchedulerState s, std::string reason, SchedulerOutputs& out);

  std::string drone_id_;
  SchedulerSettings settings_;
  SchedulerState state_ = SchedulerState::Idle;
  std::string reason_;
  double started_at_;
  std::uint32_t revision_ = 0;
  double plan_stamp_ = 0.0;
  bool has_plan_ = false;
  bool stale_plan_ = false;  // only a plan sent before this process started has come
  std::vector<PlannedAction> actions_;
  std::vector<ActionReport> progress_;
  long current_ = -1;
  std::uint64_t seq_ = 0;
  std::uint64_t current_seq_ = 0;
  std::map<std::string, MissionEvent> events_;  // as first heard
  // How much later than this plan's estimate its last event-started shot began: a chained shot is held
  // to its planned start moved by that much, so that a vehicle quicker on a go-to than planned still
  // films the part of the scene the plan placed it on.
  double plan_offset_ = 0.0;
  std::optional<VehicleState> vehicle_;
  double vehicle_time_ = -1e9;
  SafetyMap safety_;
  ContingencyMonitor monitor_;
  bool holding_ = false;  // link lost under the hold policy: hovering until it is back
  double link_lost_at_ = 0.0;
  // The vehicle layer lost the autopilot in flight (its link, a failsafe's or a pilot's mode): the
  // autopilot's own failsafe has the drone. The emergency landing waits until the layer has it back.
  bool flew_ = false;  // airborne in the latest state that was not the layer's emergency
  std::optional<AlarmKind> awaiting_vehicle_;
};

}  // namespace cf::scheduler
