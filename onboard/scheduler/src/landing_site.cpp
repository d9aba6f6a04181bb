#include "cf/scheduler/landing_site.hpp"

#include <cmath>
#include <limits>

#include "cf/common/path_planner.hpp"

namespace cf::scheduler {

Result<LandingChoice> closest_reachable_landing_site(const SafetyMap& map, const Vec3& from, double range,
                                                     double margin) {
  if (map.landing_sites.empty()) return make_error("the plan has no landing site");
  MapSpec airspace_map;
  airspace_map.no_fly_zones = map.no_fly_zones;
  airspace_map.geofence = map.geofence;
  const AirspaceMap airspace(airspace_map, PathPlannerSettings{margin});
  std::optional<LandingChoice> best;
  double nearest_out_of_range = std::numeric_limits<double>::infinity();
  std::string unreachable;
  for (std::size_t i = 0; i < map.landing_sites.size(); ++i) {
    const Vec3& site = map.landing_sites[i];
    const Vec3 above(site.x(), site.y(), from.z());
    auto path = airspace.plan(from, above);
    if (!path) {
      unreachable +=
          (unreachable.empty() ? "" : "; ") + std::string("site ") + std::to_string(i) + ": " + path.error().message;
      continue;
    }
    const double length = path_length(*path);
    if (length > range) {
      nearest_out_of_range = std::min(nearest_out_of_range, length);
      continue;
    }
    if (!best || length < best->length) best = LandingChoice{i, std::move(*path), length};
  }
  if (best) return *best;
  if (std::isfinite(nearest_out_of_range)) {
    return make_error("no landing site within " + std::to_string(static_cast<int>(range)) +
                      " m of flight: the nearest is " +
                      std::to_string(static_cast<int>(std::ceil(nearest_out_of_range))) + " m away");
  }
  return make_error("no landing site can be reached: " + unreachable);
}

}  // namespace cf::scheduler
