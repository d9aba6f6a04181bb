#pragma once
// Where a drone in trouble lands: of the landing sites its plan carries (its home first), the one at the
// end of the shortest safe path (around the no-fly zones, inside the geofence, at the drone's height,
// then down), if it can fly that far with what it has left. Chosen on board: the ground may be gone.
#include <string>
#include <vector>

#include "cf/common/mission/plan.hpp"
#include "cf/common/result.hpp"

namespace cf::scheduler {

struct LandingChoice {
  std::size_t site = 0;    // index into SafetyMap::landing_sites
  std::vector<Vec3> path;  // from the drone to above the site, at the drone's height
  double length = 0.0;     // m, the path's
};

// `range`: metres the drone can still fly (battery); `margin`: clearance from zones and fence.
Result<LandingChoice> closest_reachable_landing_site(const SafetyMap& map, const Vec3& from, double range,
                                                     double margin);

// Metres a drone at `height` above the ground with `battery` (0..1) left can still fly level: what
// remains after the descent (at ~1 m/s), at the map's cruise speed.
double remaining_range(const SafetyMap& map, double battery, double height);

// Where an emergency takes the drone: the waypoints to above the closest reachable site (empty: it lands
// where it is) and the decision in words, for the alarm and the log.
struct EmergencyRoute {
  std::vector<Vec3> waypoints;
  std::string decision;
};
EmergencyRoute emergency_route(const SafetyMap& map, const Vec3& from, double battery, bool position_known);

}  // namespace cf::scheduler
