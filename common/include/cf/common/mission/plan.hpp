#pragma once
// The runtime model of plans and execution state, shared by the planner, scheduler, executor and report.
// Plain C++: the kit converts these to and from the IDL types on the wire.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/geodesy.hpp"
#include "cf/common/mission/mission.hpp"

namespace cf {

enum class ActionKind { TakeOff, Land, GoTo, Shoot };
enum class ActionState { Pending, Running, WaitingEvent, Done, Failed, Cancelled };
enum class SchedulerState { Idle, Running, Completed, Rejected, Emergency };
enum class FlightState { LandedDisarmed, LandedArmed, TakingOff, FlyingAuto, Landing, Emergency };
enum class GpsFix { NoFix, Fix2D, Fix3D, Rtk };
// What a drone is doing, as collision avoidance weighs it: a drone that is shooting has the way.
enum class AvoidanceRole { Idle, Transit, Waiting, Shooting };
const char* to_string(AvoidanceRole r);
enum class EventSource { Manual, Auto, Scheduled };

struct NavigationAction {
  std::vector<Vec3> waypoints;  // ENU; take-off: one point whose z is the altitude
  double speed = 0.0;
  std::optional<double> yaw;    // rad at the last waypoint
  std::optional<Vec3> look_at;  // camera on this point on the way: the next shot's first framing
};

struct PlannedAction {
  std::uint32_t index = 0;
  std::string id;
  ActionKind kind = ActionKind::GoTo;
  NavigationAction navigation;
  ShotSpec shot;  // kind == Shoot: every Table I attribute (start_event empty: start on arrival)
  double planned_start = 0.0;
  double planned_end = 0.0;
  // Shoot: seconds before its start at which the drone sets off from the run-up pose (a flying start,
  // see run_up_clock); 0: it waits at the start pose and starts from rest.
  double run_up = 0.0;
};

// Where a drone may land on its own and what it must avoid on the way (local ENU).
struct SafetyMap {
  std::vector<Vec3> landing_sites;  // its home first, then the mission's landing sites
  std::vector<NoFlyZone> no_fly_zones;
  std::vector<Vec3> geofence;
  // What the drone can still fly: range = battery x endurance x cruise_speed (less the descent).
  double endurance = 0.0;     // s of flight on a full battery
  double cruise_speed = 0.0;  // m/s on the way to a landing site
  double margin = 3.0;        // m the way keeps from the zones and inside the fence
};

struct DronePlan {
  std::string drone_id;
  std::string mission_id;
  std::uint32_t revision = 0;
  GeoPoint origin;
  std::vector<PlannedAction> actions;
  SafetyMap safety;
  double stamp = 0.0;  // mission time the ground sent it
};

struct VehicleState {
  std::string drone_id;
  double stamp = 0.0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Quat attitude = Quat::Identity();
  double yaw = 0.0;
  double battery = 1.0;
  bool battery_low = false;  // the autopilot's own warning (its thresholds know the pack)
  GpsFix gps_fix = GpsFix::Rtk;
  int satellites = 0;
  double hdop = 0.0;
  FlightState flight_state = FlightState::LandedDisarmed;
  bool setpoint_fresh = false;
  AvoidanceRole role = AvoidanceRole::Idle;
};

struct MissionEvent {
  std::string id;
  double time = 0.0;
  EventSource source = EventSource::Manual;
};

// What a scheduler reports of one action of its plan (the ActionStatus topic).
struct ActionReport {
  std::string drone;
  std::uint32_t index = 0;
  std::string id;
  ActionKind kind = ActionKind::GoTo;
  ActionState state = ActionState::Pending;
  double start = -1.0;
  double end = -1.0;
  double scheduled_start = -1.0;  // event-triggered shots: event time + delay
  double lateness = 0.0;          // how much later than scheduled_start it started
  std::string reason;
};

// What a scheduler reports of itself (the SchedulerStatus topic).
struct SchedulerReport {
  std::string drone;
  std::uint32_t revision = 0;
  SchedulerState state = SchedulerState::Idle;
  std::string reason;
  long current_action = -1;
  double started_at = -1e300;        // mission time its process started
  std::vector<MissionEvent> events;  // as it heard them first
};

// On board: what the scheduler asks of the shot executor, and what the executor reports back.
enum class ExecutorOrderKind { Navigate, PrepareShot, StartShot, Stop };

struct ExecutorOrder {
  std::uint64_t seq = 0;
  ExecutorOrderKind kind = ExecutorOrderKind::Stop;
  PlannedAction action;
  double start_time = 0.0;  // StartShot: mission time at which the shot starts
};

struct ExecutorReport {
  std::uint64_t command_seq = 0;
  std::uint32_t action_index = 0;
  ActionState state = ActionState::Pending;
  double start_time = -1.0;
  double end_time = -1.0;
  std::string reason;
  bool non_finite = false;  // failed because a controller produced NaN/inf: a contingency, not a shot failure
};

// A contingency: raised on board (the drone's own, source = its id) or by the ground (source "ground",
// target_drone empty: every drone).
// Autopilot: the vehicle layer lost the autopilot (its link; a pilot or a failsafe took the mode).
enum class AlarmKind { LowBattery, GpsLoss, LinkLoss, NonFinite, Operator, Other, Autopilot };
inline constexpr const char* kGroundSource = "ground";

struct AlarmReport {
  std::string source;
  AlarmKind kind = AlarmKind::Other;
  std::string target_drone;
  std::string message;
  double stamp = 0.0;
};

// Landed (armed or not): the only states in which a drone is not flying.
inline bool on_ground(FlightState s) {
  return s == FlightState::LandedDisarmed || s == FlightState::LandedArmed;
}

const char* to_string(AlarmKind k);
const char* to_string(ActionKind k);
const char* to_string(ActionState s);
const char* to_string(SchedulerState s);
const char* to_string(FlightState s);

}  // namespace cf
