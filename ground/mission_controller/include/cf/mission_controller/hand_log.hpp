#pragma once
// The spans the director held a drone's gimbal and lens by hand (the dashboard's gimbal_override
// samples, written again while held): one record per drone and hold, from the first sample that took it
// to the one that handed it back, or to the last one heard when they stopped coming.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cf::mission_controller {

struct HandRecord {
  std::string drone;
  std::string who;
  double start = 0.0;
  double end = 0.0;
  bool handed_back = false;  // false: the samples stopped (the drone took it back on its timeout)
};

class HandLog {
 public:
  // `quiet`: a gap longer than this between samples ends a hold (the drone's own timeout).
  explicit HandLog(double quiet = 1.0) : quiet_(quiet) {}
  void on_sample(const std::string& drone, bool taken, const std::string& who, double stamp);
  [[nodiscard]] const std::vector<HandRecord>& records() const { return records_; }
  [[nodiscard]] nlohmann::json to_json() const;

 private:
  double quiet_;
  std::vector<HandRecord> records_;
  std::map<std::string, std::size_t> open_;  // drone -> its hold not handed back
};

}  // namespace cf::mission_controller
