#pragma once
// Which drone flies which `after`-sequence of shots: the assignment the planner optimises. A drone can
// take a sequence if it is not pinned elsewhere, is free by its start, can reach its start pose (along a
// path around the no-fly zones) before its expected start, and can still fly home with the battery's
// reserve left. Best: the most shots covered, then the fewest arrivals later than the margin, then the
// least flight time. Branch and bound over "each sequence to a drone or to none", exhaustive up to a node
// limit, placements tried before skipping (its first leaf is the greedy plan).
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"

namespace cf::planner {

struct PlannerSettings;
struct Sequence;
struct Pose;

// Where a drone is when it is planned: on the ground at its home at mission start (the default), or,
// when the rest of a mission is re-planned, airborne where its running action ends (its new actions
// follow that one) or on the ground where it landed (the mission's home of it is then that spot).
struct DroneStart {
  Vec3 position = Vec3::Zero();  // airborne: where it will be when free; on the ground: unused (home)
  double time = 0.0;             // mission time it is free from
  bool airborne = false;
  double battery = 1.0;  // charge then, 0..1
};
struct AssignmentScore {
  int covered_shots = 0;
  int late = 0;            // arrivals within the margin of the start (allowed, not liked)
  double flight_time = 0;  // s, all drones, home to home
  [[nodiscard]] bool better_than(const AssignmentScore& o) const;
};

class AssignmentProblem {
 public:
  // starts: one per mission drone (empty: each on the ground at its home at mission start).
  AssignmentProblem(const Mission& mission, const PlannerSettings& settings, const std::vector<Sequence>& sequences,
                    const std::vector<Pose>& start_pose, const std::vector<Pose>& end_pose,
                    const std::vector<DroneStart>& starts = {});
  ~AssignmentProblem();

  // assignment[i]: index of the drone flying sequence i, or -1. The score, or nullopt when some drone
  // cannot fly what it is given (`why` says what).
  [[nodiscard]] std::optional<AssignmentScore> score(const std::vector<int>& assignment,
                                                     std::string* why = nullptr) const;
  // The best assignment found (optimal when `visited` stays below the limit).
  [[nodiscard]] std::vector<int> solve(std::size_t node_limit, AssignmentScore& best, std::size_t& visited) const;
  // Why no drone could take sequence i on top of the rest of the assignment: "d1: busy ..; d2: ..".
  [[nodiscard]] std::string why_not(const std::vector<int>& assignment, std::size_t i) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cf::planner
