#pragma once
// The conflicts between drones, as their collision avoidance reported them: each drone warns of its
// most urgent conflict at the avoidance rate; the log merges both drones' warnings into one record per
// pair and episode (start, end, closest distance seen). An episode ends when neither drone has warned of
// the other for `quiet` seconds.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace cf::mission_controller {

struct ConflictRecord {
  std::string first, second;  // the pair's drones, in order
  double start = 0.0;
  double end = 0.0;
  double min_distance = 0.0;  // the closest the warnings saw (telemetry; the report adds ground truth)
  bool enforced = true;       // false: avoidance was disabled, only monitored
  std::size_t warnings = 0;
  // Per drone that warned of the other (it avoided it): its first and last warning. A drone that had the
  // way (shooting, the other not) has none: it flew on.
  std::map<std::string, std::pair<double, double>> avoiding;
};

class ConflictLog {
 public:
  explicit ConflictLog(double quiet = 1.0) : quiet_(quiet) {}
  void on_warning(const std::string& drone, const std::string& other, bool active, bool enforced, double distance,
                  double stamp);
  [[nodiscard]] const std::vector<ConflictRecord>& records() const { return records_; }
  [[nodiscard]] nlohmann::json to_json() const;

 private:
  double quiet_;
  std::vector<ConflictRecord> records_;
  std::map<std::pair<std::string, std::string>, std::size_t> open_;  // pair -> its latest record
};

}  // namespace cf::mission_controller
