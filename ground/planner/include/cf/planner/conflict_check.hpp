#pragma once
// Inter-drone conflicts in a plan, before flight: every drone flies its plan as planned (take-off,
// go-to legs over their planned times, shots along their predicted references, hovering in between) and
// every pair closer than the separation at the same instant, or closing on courses (straight on at their
// planned velocities) that come closer than the course separation within the horizon, is one conflict
// per interval. The second is what engages avoidance in flight (collision_avoidance.time_horizon): it
// acts on straight courses, so a plan that keeps two drones apart by turning away still makes one of
// them give way.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/mission/plan.hpp"
#include "cf/common/shots/rail.hpp"

namespace cf::planner {

// Where a drone is at a mission time if it flies its plan exactly (nothing while on the ground). A go-to
// out of a moving shot first runs on along the shot's last course while it brakes at `braking` (m/s^2;
// 0: it turns at once and flies at constant speed): a drone cannot turn back on the spot, and its course
// while it brakes is what avoidance sees; then it sets off and stops along its path at that rate. A shot's
// run-up speeds up evenly from where the drone waited onto the reference.
class PlannedTrajectory {
 public:
  PlannedTrajectory(const DronePlan& plan, const Mission& mission, const Vec3& home, double braking = 0.0);
  [[nodiscard]] std::optional<Vec3> position(double t) const;
  // The id of the action running (or waited for) at t.
  [[nodiscard]] std::string action_at(double t) const;
  [[nodiscard]] double end() const { return end_; }

 private:
  struct Segment {
    double start = 0.0, end = 0.0;
    const PlannedAction* action = nullptr;
    Rail path{{}};       // go-to, take-off, land: flown over [start + run_time, end]
    double accel = 0.0;  // m/s^2 a go-to sets off and stops at along its path (0: constant speed)
    // shoot: the predicted reference from its start, reached from run_from over its run-up
    bool shot = false;
    // A go-to out of a moving shot: from run_from at run_velocity, slowing at accel for run_time.
    Vec3 run_from = Vec3::Zero();
    Vec3 run_velocity = Vec3::Zero();
    double run_time = 0.0;
  };
  // Where a go-to's run-out has taken the drone `since` s into it.
  static Vec3 run_out_at(const Segment& s, double since);
  const Mission& mission_;
  std::vector<Segment> segments_;
  double end_ = 0.0;
};

struct PlannedConflict {
  std::string first, second;                // drones, in mission order
  std::string first_action, second_action;  // what each flies then (at the closest)
  double start = 0.0, end = 0.0;            // mission time of the interval
  double min_distance = 0.0;                // as planned
  double at = 0.0;                          // when the closest comes
  Vec3 where = Vec3::Zero();
  double closest_course = 0.0;  // the closest their straight courses come within the horizon
  bool meet = false;            // the plan itself brings them closer than the separation
};

struct ConflictRule {
  double separation = 5.0;         // m, as planned
  double horizon = 0.0;            // s the courses are looked ahead; 0: only the planned distance counts
  double course_separation = 5.0;  // m the courses of two closing drones must keep
  double step = 0.2;               // s of the grid
  double braking = 0.0;            // m/s^2 a drone slows at out of a shot into its go-to (0: at once)
  double from = 0.0;               // s: only this window of the plan is looked at
  double to = std::numeric_limits<double>::infinity();
};

std::vector<PlannedConflict> planned_conflicts(const Mission& mission, const std::vector<DronePlan>& plans,
                                               const ConflictRule& rule);

std::string describe(const PlannedConflict& c);

}  // namespace cf::planner
