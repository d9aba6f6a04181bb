#pragma once
// The mission planner: assigns the `after`-sequences of shots to drones (assignment.hpp: the most shots
// covered, then the fewest arrivals within the margin, then the least flight time) and inserts the
// navigation actions, whose go-to legs follow paths around the no-fly zones. Shots it cannot cover are
// reported with the reason; the mission is refused unless allow_partial.
#include <map>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/mission/plan.hpp"
#include "cf/common/mission/vehicle_timing.hpp"
#include "cf/common/planning/transit_3d.hpp"
#include "cf/common/result.hpp"
#include "cf/planner/assignment.hpp"
#include "cf/planner/conflict_check.hpp"
#include "cf/planner/conflict_resolution.hpp"

namespace cf::planner {

struct PlannerSettings {
  double takeoff_altitude = 10.0;  // m above home
  // How long each drone takes to take off, land and change speed: its vehicle layer's figures where it
  // announced them (by drone id), these for the others.
  VehicleTiming timing;
  std::map<std::string, VehicleTiming> drone_timing;
  [[nodiscard]] const VehicleTiming& timing_of(const std::string& drone) const {
    const auto it = drone_timing.find(drone);
    return it == drone_timing.end() ? timing : it->second;
  }
  double cruise_fraction = 0.8;       // of the drone's max_speed, for go-to legs
  double battery_reserve = 0.2;       // fraction of the endurance never planned
  double reposition_threshold = 2.0;  // m between chained shots beyond which a go-to is inserted
  double arrival_margin = 3.0;        // s: arrive at least this early at a start pose
  // s a drone may reach a shot's start after the shot's expected start (its event's expected time and
  // delay) and still be given it: events are estimates and the drones wait for them, so a late arrival
  // is a warning with the earliest time the event can come for its shots to start on time; beyond this
  // the shot is not planned on that drone.
  double late_start_limit = 15.0;
  // s of flying start for a virtual-traj shot whose reference moves at its start: the drone waits at the
  // run-up pose and sets off this long before the shot (a shot started by an event: at most its delay
  // and the event's lead, below).
  double run_up = 3.0;
  // s ahead of its time the ground sends each event (by id): a drone knows that long before a shot on it
  // starts (the ground raises a scheduled event ahead; a detector's event comes after the fact: none).
  std::map<std::string, double> event_lead;
  [[nodiscard]] double lead_of(const std::string& event) const {
    const auto it = event_lead.find(event);
    return it == event_lead.end() ? 0.0 : it->second;
  }
  std::size_t exhaustive_limit =
      1'000'000;             // search nodes; beyond, the best plan found so far (100 shots x 10 drones: < 1 s)
  double zone_margin = 3.0;  // m a navigation leg keeps from no-fly zones and the geofence
  // Where a go-to may pass under or over a zone (a map with bridges or low buildings): the altitude band
  // and OMPL's search time per leg.
  Transit3dSettings transit{.min_altitude = 2.0, .max_altitude = 120.0, .time_limit = 0.05};
  bool allow_partial = false;  // plan what can be covered (the rest reported) instead of refusing the mission
  // s an arrival may come after a shot's start and still count (late): 0 when planning a mission;
  // re-planning in flight works from estimates of when running actions end, so it allows a little.
  double start_tolerance = 0.0;
  // m: planned paths and shot references closer than this at the same instant are reported as
  // conflicts (the avoidance radius in flight: min separation 3 m + buffer 2 m); 0: no check
  double conflict_separation = 5.0;
  // s and m: two drones closing on courses (straight on at their planned velocities) that come closer
  // than course_separation within the horizon are a conflict too: avoidance acts on courses
  // (collision_avoidance.time_horizon), and a flight strays from its plan by metres (a target's real
  // motion, a go-to's acceleration), hence twice the radius. Horizon 0: planned distance only.
  double conflict_horizon = 6.0;
  double conflict_course_separation = 10.0;
  // Fly a crossing go-to in a layer above the other drone where time allows. Off by default: on long
  // missions each try re-runs the conflict check, minutes on the longest original missions.
  bool resolve_conflicts = false;
};

inline ConflictRule conflict_rule(const PlannerSettings& s) {
  ConflictRule rule{s.conflict_separation, s.conflict_horizon, s.conflict_course_separation};
  rule.braking = s.timing.acceleration;
  return rule;
}

std::vector<DroneStart> default_starts(const Mission& mission);

// s a go-to loses at each intermediate waypoint: it flies gentle corners through, slowing for the turn
// (0.5 s a corner measured round no_fly_detour's zone at 4 m/s), and stops at sharp ones; an estimate on
// the safe side.
inline constexpr double kCornerTime = 1.0;
// A go-to path as (length, |height change|) per segment.
using LegSegments = std::vector<std::pair<double, double>>;
// Time to fly a go-to path (from its first point) at `speed` along it, each segment's climb or descent
// within `climb_rate` (a steep segment takes its height's time), kCornerTime at each corner, and its
// start and stop at `acceleration`.
double leg_time(const LegSegments& segments, double speed, const VehicleTiming& timing);
double leg_time(const std::vector<Vec3>& path, double speed, const VehicleTiming& timing);

struct Pose {
  Vec3 position = Vec3::Zero();
  double yaw = 0.0;
  Vec3 look_at = Vec3::Zero();  // what the camera films at that moment
};

// Where the drone is (and faces) tau seconds into a shot expected to start at mission time `start`, with
// the RT moving as planned: along its rail, or (virtual-path, actual-target) with its target as the
// target's route and speed predict.
Pose shot_pose(const ShotSpec& shot, const Mission& mission, double start, double tau);

// The run-up a shot expected to start at `start` gets (seconds, 0 for none): if its reference is moving
// then (a rail at its speed, or a target already under way), the drone sets off before the start and is
// under way at it. A chained shot always has the time; one started by an event only within its delay.
double shot_run_up(const ShotSpec& shot, const Mission& mission, double start, bool chained,
                   const PlannerSettings& settings);

// The fastest horizontal speed the shot's reference asks for (sampled every 0.5 s).
double max_reference_speed(const ShotSpec& shot, const Mission& mission, double start);

struct Sequence {
  std::vector<const ShotSpec*> shots;
  std::vector<double> shot_starts;  // expected start of each shot
  std::string event;
  double start = 0.0;  // expected start of the first shot
  double end = 0.0;    // expected end of the last shot (with repositioning between shots)
  std::string pin;
};

struct UncoveredShot {
  std::string shot_id;
  std::string reason;  // why no drone can take its sequence, drone by drone
};

struct MissionPlan {
  std::vector<DronePlan> plans;                   // one per drone, possibly empty
  std::map<std::string, std::string> shot_drone;  // shot id -> drone id
  std::vector<std::string> warnings;
  std::vector<UncoveredShot> uncovered;  // only with allow_partial (else the mission is refused)
  std::vector<int> assignment;           // per sequence (build_sequences order): drone index, or -1
  AssignmentScore score;
  bool optimal = true;                     // the search was exhaustive (below exhaustive_limit nodes)
  double expected_end = 0.0;               // mission time when the last drone should have landed
  std::vector<PlannedConflict> conflicts;  // inter-drone conflicts of the plan as planned (also in warnings)
  std::vector<ResolvedConflict> resolved;  // the conflicts the planner moved a go-to's layer for
};

std::vector<Sequence> build_sequences(const Mission& mission, const PlannerSettings& settings);

// What the assignment is chosen over: the sequences and where each starts (its run-up pose) and ends.
struct PlanningInput {
  std::vector<Sequence> sequences;
  std::vector<Pose> start_pose, end_pose;
};
PlanningInput planning_input(const Mission& mission, const PlannerSettings& settings);
// starts: one per mission drone, or empty for default_starts.
Result<MissionPlan> plan_mission(const Mission& mission, const PlannerSettings& settings, std::uint32_t revision = 1,
                                 const std::vector<DroneStart>& starts = {});

// The plan for a person to read before flight: who flies which shot, each drone's actions with their
// planned times, the warnings and the planned conflicts.
std::string summary(const Mission& mission, const MissionPlan& plan);

}  // namespace cf::planner
