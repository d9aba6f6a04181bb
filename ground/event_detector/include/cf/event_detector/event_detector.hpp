#pragma once
// The ground's event detector (pure logic): an `auto` event fires when an estimate of its target comes
// within the event's radius of its point (mission `when: {target, reaches, radius}`). Each event fires
// once. The time it carries is when the target crossed into the region, interpolated between the last
// estimate outside and the first inside (estimates are 20 Hz; events carry their time so that drones
// start shots together, not when the estimate happened to arrive).
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"

namespace cf::event_detector {

struct DetectorSettings {
  double max_interpolation_gap = 1.0;  // s: estimates further apart give the first inside's own time
};

struct TargetFix {
  std::string target_id;
  std::string estimator;  // which drone's tracker made it: each is a separate time series
  Vec3 position = Vec3::Zero();
  double stamp = 0.0;  // mission time the estimate is for
  bool stale = false;  // no fix for a while: not evidence of where the target is
};

struct DetectedEvent {
  std::string event_id;
  double time = 0.0;
  std::string reason;  // for the log: which target, how close
};

class EventDetector {
 public:
  EventDetector(const Mission& mission, const DetectorSettings& settings);
  // New events this estimate makes fire (usually none).
  std::vector<DetectedEvent> on_estimate(const TargetFix& fix);
  // An event raised by anyone (the director, or this detector before a restart) never fires again.
  void on_raised(const std::string& event_id);
  [[nodiscard]] std::size_t watching() const { return watched_.size() - fired_.size(); }

 private:
  struct Watched {
    std::string id;
    std::string target;
    Vec3 point;
    double radius;
  };
  DetectorSettings settings_;
  std::vector<Watched> watched_;
  std::set<std::string> fired_;
  std::map<std::pair<std::string, std::string>, TargetFix> last_;  // (target, estimator) -> last fix
};

}  // namespace cf::event_detector
