#pragma once
// How a simulated target moves once it starts: along its `route` at its `speed` (turning at each corner
// on a curve no tighter than its turn radius, as a rider or a boat does), or along a recorded
// `track` (a real GPS log: times relative to its first row, linear between rows, still after the last).
// The simulator moves its targets with it; the planner predicts where they will be with it.
#include <string>
#include <vector>

#include "cf/common/geodesy.hpp"
#include "cf/common/mission/diagnostics.hpp"
#include "cf/common/mission/mission.hpp"
#include "cf/common/shots/rail.hpp"

namespace cf {

class TargetMotion {
 public:
  explicit TargetMotion(const TargetSpec& spec);
  // `since`: seconds since the target started moving (<= 0: at its first point).
  [[nodiscard]] Vec3 position(double since) const;
  [[nodiscard]] Vec3 velocity(double since) const;
  // Where it goes from `since` on (first point: position(since)), and its mean speed along it.
  [[nodiscard]] std::vector<Vec3> path_from(double since) const;
  [[nodiscard]] double mean_speed() const;
  // The route as it is travelled (corners rounded), for a target without a recorded track.
  [[nodiscard]] const Rail& route() const { return route_; }
  [[nodiscard]] bool follows_track() const { return !track_.empty(); }
  // How far along its route it is `since` seconds after it set off.
  [[nodiscard]] double arc_length(double since) const { return travelled(since); }

 private:
  // Arc length along the route and speed, `since` seconds after it set off.
  [[nodiscard]] double travelled(double since) const;
  [[nodiscard]] double speed_at(double since) const;
  std::vector<TrackPoint> track_;
  Rail route_;
  double speed_;
  double acceleration_;
};

// Reads a track CSV: rows "time,lat,lon,alt" (seconds, degrees, degrees, metres; a first row that is not
// numbers is a header; '#' starts a comment), times strictly increasing, at least two rows. Positions
// come out in the mission's local frame. Errors name the CSV file, its line and `key_path`.
std::vector<TrackPoint> read_track_csv(const std::string& path, const LocalFrame& frame, const std::string& key_path,
                                       Diagnostics& diags);

}  // namespace cf
