#pragma once
// The reactive avoidance of one drone: the neighbours' telemetry, brought to now with their velocity
// (the link is late and lossy), predicts conflicts over a horizon; ORCA turns them into the velocity
// closest to what the shot wants that keeps every pair apart.
#include <map>
#include <optional>
#include <string>

#include "cf/collision_avoidance/orca.hpp"
#include "cf/common/mission/plan.hpp"

namespace cf::avoidance {

struct AvoidanceSettings {
  double min_separation = 3.0;     // m that must always stay between two drones
  double buffer = 2.0;             // m kept on top: tracking error, the other's unknown acceleration
  double age_inflation = 2.0;      // m of radius per second of a neighbour state's age
  double neighbour_timeout = 1.0;  // s: older states are dropped (that drone is silent)
  double range = 80.0;             // m: drones further than this are not considered
  double max_speed = 6.0;          // m/s of an avoidance velocity
  double hold_time = 1.0;          // s a warning stays active after its last conflict (no chattering)
  // s: a shooting drone leaves the avoidance to a drone that is not shooting only while that drone's
  // state is at most this old (it is known to be there, avoiding); else it takes its half again.
  double right_of_way_age = 0.5;
  OrcaSettings orca;
};

// The latest telemetry of one other drone.
struct NeighbourState {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double stamp = 0.0;  // mission time of the measurement
  FlightState flight_state = FlightState::FlyingAuto;
  AvoidanceRole role = AvoidanceRole::Transit;
};

// How much of the avoidance between this drone and a neighbour this drone takes (ORCA's responsibility),
// by what each is doing (the paper's priority levels): a drone that is waiting, in transit or idle gives
// way to one that is shooting (0 for the shooter: the other does all of it); two of one rank share it;
// a neighbour taking off, landing or in trouble does not avoid (1: this one does all). The shooter takes
// its half again when the other's state is older than right_of_way_age or the two are already closer
// than the minimum separation: the way is given, never assumed.
double avoidance_share(AvoidanceRole own, const NeighbourState& other, double age, double distance,
                       const AvoidanceSettings& s);

struct AvoidanceDecision {
  bool active = false;
  std::string other;  // the drone of the most urgent conflict
  double time_to_closest = 0.0;
  double closest_distance = 0.0;  // predicted, with the wanted velocity
  double distance = 0.0;          // now
  Vec3 velocity = Vec3::Zero();   // to be flown instead of the wanted one while active
  std::size_t neighbours = 0;     // drones taken into account
};

class CollisionAvoider {
 public:
  explicit CollisionAvoider(const AvoidanceSettings& settings) : s_(settings) {}

  // A neighbour's telemetry; an older sample than the one held is ignored (reordered by the link).
  void on_neighbour(const std::string& id, const NeighbourState& state);
  // One avoidance step for this drone flying `own` and wanting `wanted`.
  // `role`: what this drone is doing (its executor says so with the wanted velocity).
  AvoidanceDecision step(const VehicleState& own, const Vec3& wanted, AvoidanceRole role, double now);

  [[nodiscard]] std::size_t known() const { return neighbours_.size(); }
  [[nodiscard]] std::uint64_t reordered() const { return reordered_; }

 private:
  AvoidanceSettings s_;
  std::map<std::string, NeighbourState> neighbours_;
  std::vector<OrcaPlane> planes_;  // reused between steps
  struct PlaneOwner {
    std::string id;
    double distance = 0.0;
    ClosestApproach approach;
  };
  std::vector<PlaneOwner> plane_owners_;  // the neighbour of each plane
  double last_conflict_ = -1e9;
  std::string last_other_;
  std::uint64_t reordered_ = 0;
};

}  // namespace cf::avoidance
