#pragma once
// Ground truth for the report: true drone, camera and target states as CSV, one row per sample.
#include <fstream>
#include <string>

#include "cf/simulator/world.hpp"

namespace cf::sim {

class TruthRecorder {
 public:
  // Writes DIR/truth_drones.csv and DIR/truth_targets.csv; an empty dir records nothing.
  explicit TruthRecorder(const std::string& dir);
  void record(double now, SimWorld& world);
  void flush();

 private:
  std::ofstream drones_;
  std::ofstream targets_;
};

}  // namespace cf::sim
