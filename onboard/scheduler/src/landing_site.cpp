#include "cf/scheduler/landing_site.hpp"

#include <spdlog/fmt/fmt.h>

#include <cmath>
#include <limits>

#include "cf/common/planning/path_planner.hpp"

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

double remaining_range(const SafetyMap& map, double battery, double height) {
  constexpr double kDescentRate = 1.0;  // m/s, the autopilot's landing speed
  const double seconds = battery * map.endurance - std::max(0.0, height) / kDescentRate;
  return std::max(0.0, seconds) * map.cruise_speed;
}

EmergencyRoute emergency_route(const SafetyMap& map, const Vec3& from, double battery, bool position_known) {
  if (!position_known) return {{}, "landing where it is (no position to navigate by)"};
  const double ground = map.landing_sites.empty() ? 0.0 : map.landing_sites.front().z();
  const double range = remaining_range(map, battery, from.z() - ground);
  auto choice = closest_reachable_landing_site(map, from, range, map.margin);
  if (!choice) return {{}, "landing where it is: " + choice.error().message};
  const Vec3& site = map.landing_sites[choice->site];
  const std::string name = choice->site == 0 ? "its home" : fmt::format("landing site {}", choice->site);
  if (choice->length < 1.0) return {{}, "landing on " + name + ", right below"};
  EmergencyRoute route;
  route.waypoints.assign(choice->path.begin() + 1, choice->path.end());
  route.decision =
      fmt::format("flying {:.0f} m to {} ({:.0f}, {:.0f}), then landing", choice->length, name, site.x(), site.y());
  return route;
}

}  // namespace cf::scheduler
