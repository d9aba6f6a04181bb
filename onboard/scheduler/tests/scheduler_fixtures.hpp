#pragma once
// Plans, vehicle states and executor reports for the scheduler's tests.
#include <string>
#include <vector>

#include "cf/common/mission/plan.hpp"

namespace cf::scheduler::fixtures {

inline PlannedAction nav(std::uint32_t i, ActionKind k, const Vec3& wp) {
  PlannedAction a;
  a.index = i;
  a.id = std::string(to_string(k)) + "-" + std::to_string(i);
  a.kind = k;
  if (k != ActionKind::Land) a.navigation.waypoints = {wp};
  return a;
}

inline PlannedAction shot(std::uint32_t i, const std::string& id, const std::string& event, double delay) {
  PlannedAction a;
  a.index = i;
  a.id = id;
  a.kind = ActionKind::Shoot;
  a.shot.id = id;
  a.shot.type = ShotType::Static;
  a.shot.duration = 10;
  a.shot.rt_path = {{0, 0, 0}};
  a.shot.start_event = event;
  a.shot.start_delay = delay;
  return a;
}

// A shot started by the one before it (`after`), planned at `planned_start` with `run_up` s of run-up.
inline PlannedAction chained(std::uint32_t i, const std::string& id, double planned_start, double run_up) {
  PlannedAction a = shot(i, id, "", 0.0);
  a.planned_start = planned_start;
  a.run_up = run_up;
  return a;
}

inline DronePlan plan_with(std::vector<PlannedAction> actions) {
  DronePlan p;
  p.drone_id = "d1";
  p.revision = 1;
  p.actions = std::move(actions);
  return p;
}

inline VehicleState healthy(FlightState fs = FlightState::LandedDisarmed) {
  VehicleState s;
  s.drone_id = "d1";
  s.battery = 0.9;
  s.gps_fix = GpsFix::Rtk;
  s.flight_state = fs;
  return s;
}

inline MissionEvent event(const std::string& id, double time) {
  MissionEvent e;
  e.id = id;
  e.time = time;
  return e;
}

inline ExecutorReport report(const ExecutorOrder& o, ActionState state, double start, double end,
                             const std::string& reason = "") {
  ExecutorReport r;
  r.command_seq = o.seq;
  r.action_index = o.action.index;
  r.state = state;
  r.start_time = start;
  r.end_time = end;
  r.reason = reason;
  return r;
}

inline ExecutorReport done(const ExecutorOrder& o, double start, double end) {
  return report(o, ActionState::Done, start, end);
}

}  // namespace cf::scheduler::fixtures
