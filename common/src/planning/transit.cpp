#include "cf/common/planning/transit.hpp"

#include <algorithm>
#include <cmath>

namespace cf {

double transit_time(const std::vector<Vec3>& path, const TransitSpeeds& speeds) {
  double t = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec3 d = path[i] - path[i - 1];
    t += std::max(d.norm() / speeds.horizontal, std::abs(d.z()) / speeds.climb);
  }
  return t;
}

TransitPlanner::TransitPlanner(const MapSpec& map, const PathPlannerSettings& path, const Transit3dSettings& band)
    : map_(map), airspace_(map, path), band_(band) {
  // Under a zone means at least the margin below its floor, over it the margin above its ceiling.
  for (const auto& z : map.no_fly_zones) {
    three_d_ = three_d_ || z.floor >= band.min_altitude + path.margin || z.ceiling <= band.max_altitude - path.margin;
  }
}

Result<std::vector<Vec3>> TransitPlanner::plan(const Vec3& from, const Vec3& to, const TransitSpeeds& speeds) const {
  auto flat = airspace_.plan(from, to);
  if (!three_d_ || (flat.ok() && flat->size() == 2)) return flat;
  // An end outside the band (a home below it) cannot be searched in 3-D: the 2-D answer stands.
  const auto in_band = [&](const Vec3& p) { return p.z() >= band_.min_altitude && p.z() <= band_.max_altitude; };
  if (!in_band(from) || !in_band(to)) return flat;
  auto spatial = plan_transit_3d(airspace_, map_, from, to, band_);
  if (!spatial.ok()) return flat;
  if (!flat.ok() || transit_time(*spatial, speeds) < transit_time(*flat, speeds)) return spatial;
  return flat;
}

}  // namespace cf
