#pragma once
// Transit in 3-D through an airspace whose zones have a floor and a ceiling (a bridge's deck, a low
// building, a crane's jib): where the exact 2-D planner (AirspaceMap::plan, heights linear from end to
// end) can only go round, or not at all, a drone may pass under or over. OMPL's RRT* (asymptotically
// optimal for path length) searches the box of the geofence and the altitude band, every state and
// every motion checked with the AirspaceMap's own FCL geometry (the margin kept from every zone and the
// fence); the path found is shortened and smoothed (OMPL's PathSimplifier) and every segment checked
// again. Where the map is 2-D (zones from the ground to above the band), the 2-D planner's exact answer is
// the reference: the tests hold this one to within 10 % of it.
#include <vector>

#include "cf/common/geometry.hpp"
#include "cf/common/mission/mission.hpp"
#include "cf/common/planning/path_planner.hpp"
#include "cf/common/result.hpp"

namespace cf {

struct Transit3dSettings {
  double min_altitude = 2.0;    // m above the origin: the band a transit may use
  double max_altitude = 120.0;  // m
  double time_limit = 0.5;      // s of search; the best path found by then
  bool first_solution = false;  // stop at the first path found (then shortened): faster, maybe longer
  double bounds_margin = 50.0;  // m round the ends and zones when the map has no geofence
};

// A free path from `from` to `to` (both included) within the band, or an error saying why there is none
// (an end not free, or nothing found in the time).
Result<std::vector<Vec3>> plan_transit_3d(const AirspaceMap& airspace, const MapSpec& map, const Vec3& from,
                                          const Vec3& to, const Transit3dSettings& settings);

}  // namespace cf
