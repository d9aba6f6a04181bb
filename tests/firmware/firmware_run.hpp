#pragma once
// A mission flown on real firmware vehicles, and what the report must show of it.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cf/test/firmware.hpp"
#include "cf/test/support.hpp"

namespace cf::test {

struct FirmwareRun {
  std::string mission;  // its file, in the source tree
  int exit_code = -1;
  std::string output;
  std::string out;  // the run's folder
  nlohmann::json report, log;
};

// `cinefleet run MISSION` on the fleet's vehicles (recorded: the report is measured from the recording),
// the events raised by hand at their mission times (each one `event_lead` s ahead of its time).
FirmwareRun fly_on_firmware(const FirmwareFleet& fleet, const std::string& mission, const TempDir& dir,
                            const std::vector<std::pair<std::string, double>>& events,
                            const std::vector<std::string>& extra = {}, double event_lead = 3.0);

// Every shot done, its settled position error RMS under 0.3 m on a virtual rail (0.5 m following a
// target), its settled pointing under 1 degree (3 on a real target), started within 0.5 s of its plan
// (moved by its event's delay); each event's shots started together (within 20 ms); the figures measured
// from the vehicles' telemetry.
void expect_every_shot_within_the_bars(const FirmwareRun& run);
// Each drone's vehicle layer had its fence accepted by its autopilot.
void expect_the_fence_accepted(const FirmwareRun& run, const std::vector<std::string>& drones);

}  // namespace cf::test
