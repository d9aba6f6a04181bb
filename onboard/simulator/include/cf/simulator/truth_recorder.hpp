#pragma once
// Ground truth for the report: true drone, camera and target states, one row per sample, as CSV files
// and (the component's side) as the simulation's truth topics that a recording keeps.
#include <fstream>
#include <string>
#include <vector>

#include "cf/simulator/world.hpp"

namespace cf::sim {

struct DroneTruthRow {
  std::string id;
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero(), acceleration = Vec3::Zero();
  double yaw = 0.0, battery = 0.0;
  FlightState flight_state = FlightState::LandedDisarmed;
  Quat camera = Quat::Identity();
  Vec3 gimbal_rate = Vec3::Zero();
  bool recording = false;
};

struct TargetTruthRow {
  std::string id;
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero();
};

struct TruthRows {
  double time = 0.0;
  std::vector<DroneTruthRow> drones;
  std::vector<TargetTruthRow> targets;  // only from the simulator that is the targets' devices
};

TruthRows truth_rows(double now, SimWorld& world, bool targets);

class TruthRecorder {
 public:
  // Writes DIR/DRONES_FILE (none if empty) and, with `targets`, DIR/truth_targets.csv; an empty dir
  // records nothing.
  TruthRecorder(const std::string& dir, const std::string& drones_file, bool targets);
  void record(const TruthRows& rows);
  void flush();

 private:
  std::ofstream drones_;
  std::ofstream targets_;
};

}  // namespace cf::sim
