#include "cf/mission_controller/conflict_log.hpp"

#include <algorithm>

namespace cf::mission_controller {

void ConflictLog::on_warning(const std::string& drone, const std::string& other, bool active, bool enforced,
                             double distance, double stamp) {
  if (!active || other.empty() || other == drone) return;  // "over": the quiet time closes it
  const auto pair = std::minmax(drone, other);
  const auto key = std::make_pair(pair.first, pair.second);
  const auto it = open_.find(key);
  if (it != open_.end()) {
    ConflictRecord& r = records_[it->second];
    if (stamp <= r.end + quiet_) {
      r.start = std::min(r.start, stamp);  // the other drone's warnings may arrive in another order
      r.end = std::max(r.end, stamp);
      r.min_distance = std::min(r.min_distance, distance);
      r.enforced = r.enforced && enforced;
      ++r.warnings;
      auto [span, first] = r.avoiding.try_emplace(drone, stamp, stamp);
      if (!first) span->second = {std::min(span->second.first, stamp), std::max(span->second.second, stamp)};
      return;
    }
  }
  open_[key] = records_.size();
  records_.push_back({key.first, key.second, stamp, stamp, distance, enforced, 1, {{drone, {stamp, stamp}}}});
}

nlohmann::json ConflictLog::to_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : records_) {
    nlohmann::json avoiding = nlohmann::json::object();
    for (const auto& [drone, span] : r.avoiding) avoiding[drone] = {span.first, span.second};
    out.push_back({{"drones", {r.first, r.second}},
                   {"start", r.start},
                   {"end", r.end},
                   {"min_distance_reported_m", r.min_distance},
                   {"avoided", r.enforced},
                   {"warnings", r.warnings},
                   {"avoiding", avoiding}});
  }
  return out;
}

}  // namespace cf::mission_controller
