#pragma once
// A go-to leg's path through the airspace. Where every zone stands from below the transit band to above
// it, going over or under is no option and the 2-D visibility-graph planner's path is the shortest there
// is: it is used alone. Where some zone has a floor or a ceiling within the band (a bridge, a low
// building, a crane's jib), OMPL's 3-D planner searches too and the quicker of the two paths is flown
// (climbing is slower than flying level), so a 3-D map never gets a worse path than 2-D gave.
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/planning/path_planner.hpp"
#include "cf/common/planning/transit_3d.hpp"
#include "cf/common/result.hpp"

namespace cf {

struct TransitSpeeds {
  double horizontal = 4.0;  // m/s
  double climb = 2.0;       // m/s, up or down
};

// Seconds to fly a path at its speed along each segment, a steep segment taking its height's time at
// the climb rate (turns not counted).
double transit_time(const std::vector<Vec3>& path, const TransitSpeeds& speeds);

class TransitPlanner {
 public:
  TransitPlanner(const MapSpec& map, const PathPlannerSettings& path, const Transit3dSettings& band);

  [[nodiscard]] Result<std::vector<Vec3>> plan(const Vec3& from, const Vec3& to, const TransitSpeeds& speeds) const;
  [[nodiscard]] const AirspaceMap& airspace() const { return airspace_; }

 private:
  MapSpec map_;
  AirspaceMap airspace_;
  Transit3dSettings band_;
  bool three_d_ = false;  // some zone's floor or ceiling lies within the band: 3-D paths are searched too
};

}  // namespace cf
