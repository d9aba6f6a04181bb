#pragma once
// A report's inputs from a recording (`cinefleet report MISSION FILE.mcap`): the mission controller's
// last log document (cinefleet/mission_log), and the flown paths: the simulator's ground truth where
// the recording has it (sim/drone_truth), else each drone's own telemetry (its state on board at its
// full rate, or the fleet state the ground hears: the autopilot's position estimate) with its gimbal's
// reported attitude and its camera's state. Targets from the simulator's truth (sim/target_truth) where
// recorded, else from their GPS devices' fixes (cinefleet/target_measurement).
#include <nlohmann/json.hpp>
#include <string>

#include "cf/common/result.hpp"
#include "cf/report/report.hpp"

namespace cf::report {

enum class PathSource { Auto, Truth, Telemetry };  // Auto: the truth where recorded

struct RecordedRun {
  nlohmann::json log;
  Truth truth;
  bool ground_truth = false;      // the paths are the simulator's truth, not the drones' estimates
  RunInfo info;                   // speed and durations as the recording's clocks give them
  std::string paths_from;         // which topics the paths came from, for the user
  std::uint64_t undecodable = 0;  // samples whose bytes are not their type's (skipped)
};

Result<RecordedRun> read_recorded_run(const std::string& mcap_file, PathSource source = PathSource::Auto);

}  // namespace cf::report
