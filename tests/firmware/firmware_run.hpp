#pragma once
// A mission flown on real firmware vehicles, and what the report must show of it.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cf/test/firmware.hpp"
#include "cf/test/support.hpp"

namespace cf::test {

struct FirmwareRun {
  FirmwareKind kind;    // whose autopilots flew it (real or simulated)
  std::string mission;  // its file, in the source tree (or an absolute path)
  int exit_code = -1;
  std::string output;
  std::string out;  // the run's folder
  nlohmann::json report, log;
};

// `cinefleet run MISSION` on the fleet's vehicles at their clock's rate (recorded: the report is measured
// from the recording), the events raised by hand at their mission times (each one `event_lead` s ahead
// of its time); `extra`: more settings (another fleet's run_args()).
// `timeout`: the mission seconds after which the run gives up (a drone an autopilot holds in the air).
FirmwareRun fly_on_firmware(const FirmwareFleet& fleet, const std::string& mission, const TempDir& dir,
                            const std::vector<std::pair<std::string, double>>& events,
                            const std::vector<std::string>& extra = {}, double event_lead = 3.0,
                            double timeout = 400.0);
// The same mission on the simulator's own autopilots speaking `kind`'s MAVLink (its embedded stand-in for
// the firmware), at `speed`, the events raised at the same mission times; in `dir`'s "simulated".
FirmwareRun fly_on_simulated_autopilots(FirmwareKind kind, const std::string& mission, const TempDir& dir,
                                        const std::vector<std::pair<std::string, double>>& events, double speed);

// Every shot done, its settled position error RMS under 0.3 m on a virtual rail (0.5 m following a
// target), its settled pointing under 1 degree (3 on a real target), started within 0.5 s of its plan
// (moved by its event's delay); each event's shots started together (within 20 ms); the figures measured
// from the vehicles' telemetry.
void expect_every_shot_within_the_bars(const FirmwareRun& run);
// Each drone's take-off and landing, and the whole mission, as long on the real firmware as on its
// simulated stand-in, within 20 %.
void expect_durations_alike(const FirmwareRun& real, const FirmwareRun& simulated);
// The simulated run's report measured from its recorded telemetry alone (what a real flight gives) within
// 0.1 m and 0.5 degrees, shot by shot, of the one measured from the simulator's truth.
void expect_telemetry_report_as_truth(const FirmwareRun& simulated);
// Each drone's gimbal attitude as the vehicle layer reported it, shot by shot, within 0.5 degrees RMS of the
// pointing in the autopilot's own log (`logs`: drone -> its ulog or dataflash file), read by `reader`
// (tests/peers/autopilot_log/gimbal_log.mjs, where its npm packages are).
void expect_gimbal_as_the_autopilot_logged(const FirmwareRun& run, const std::map<std::string, std::string>& logs,
                                           const std::string& reader);
// Each drone's vehicle layer had its fence accepted by its autopilot.
void expect_the_fence_accepted(const FirmwareRun& run, const std::vector<std::string>& drones);

}  // namespace cf::test
