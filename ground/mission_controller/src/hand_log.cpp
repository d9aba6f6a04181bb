#include "cf/mission_controller/hand_log.hpp"

namespace cf::mission_controller {

void HandLog::on_sample(const std::string& drone, bool taken, const std::string& who, double stamp) {
  const auto it = open_.find(drone);
  const bool open = it != open_.end() && stamp <= records_[it->second].end + quiet_;
  if (!taken) {
    if (open) {
      records_[it->second].end = stamp;
      records_[it->second].handed_back = true;
    }
    if (it != open_.end()) open_.erase(it);
    return;
  }
  if (open) {
    records_[it->second].end = stamp;
    return;
  }
  open_[drone] = records_.size();
  records_.push_back({drone, who, stamp, stamp, false});
}

nlohmann::json HandLog::to_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : records_) {
    out.push_back(
        {{"drone", r.drone}, {"who", r.who}, {"start", r.start}, {"end", r.end}, {"handed_back", r.handed_back}});
  }
  return out;
}

}  // namespace cf::mission_controller
