#pragma once
// Collision-free paths through the mission's airspace: no-fly zones are vertical prisms (polygon, floor,
// ceiling) kept `margin` metres away, and the path stays `margin` inside the geofence. The planner is a
// visibility graph (start, goal and the zones' and fence's corners pushed out by the margin) searched
// with Dijkstra: for polygonal prisms it gives the shortest path exactly, deterministically and in
// microseconds, where a sampling planner (OMPL's RRT*) gives an approximate one. Every segment is checked
// with FCL: a capsule of the margin's radius along the segment against the zones, cut into convex
// triangular prisms.
#include <memory>
#include <vector>

#include "cf/common/geometry.hpp"
#include "cf/common/mission/mission.hpp"
#include "cf/common/result.hpp"

namespace cf {

struct PathPlannerSettings {
  double margin = 3.0;  // m kept from every zone and inside the geofence
};

class AirspaceMap {
 public:
  AirspaceMap(const MapSpec& map, const PathPlannerSettings& settings);
  ~AirspaceMap();
  AirspaceMap(AirspaceMap&&) noexcept;
  AirspaceMap& operator=(AirspaceMap&&) noexcept;

  // True when a drone flying straight from a to b keeps the margin from every zone and the fence.
  [[nodiscard]] bool segment_is_free(const Vec3& a, const Vec3& b) const;
  [[nodiscard]] bool point_is_free(const Vec3& p) const;
  // The shortest free path from `from` to `to` (both included); its height goes linearly from one to the
  // other along the way. An error says why there is none (an end inside a zone, or walled in).
  [[nodiscard]] Result<std::vector<Vec3>> plan(const Vec3& from, const Vec3& to) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Length of a polyline.
double path_length(const std::vector<Vec3>& path);

}  // namespace cf
