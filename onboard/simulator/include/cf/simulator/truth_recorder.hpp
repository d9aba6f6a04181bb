#pragma once
// Ground truth for the report: true drone, camera and target states as CSV, one row per sample.
#include <fstream>
#include <string>

#include "cf/simulator/world.hpp"

namespace cf::sim {

class TruthRecorder {
 public:
  // Writes DIR/DRONES_FILE (none if empty) and, with `targets`, DIR/truth_targets.csv; an empty dir
  // records nothing.
  TruthRecorder(const std::string& dir, const std::string& drones_file, bool targets);
  void record(double now, SimWorld& world);
  void flush();

 private:
  std::ofstream drones_;
  std::ofstream targets_;
};

}  // namespace cf::sim
