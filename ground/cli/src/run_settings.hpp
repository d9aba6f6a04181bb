#pragma once
// `cinefleet run --set [DRONE:]KEY=VALUE`: a setting for the components that read KEY's section (its
// first dotted part), on every drone or only on DRONE. `dds.*` and `log.*` go to every component;
// `launch.*` is the run's own (how the components go into processes).
#include <map>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/result.hpp"

namespace cf::cli {

struct RunSettings {
  std::map<std::string, std::vector<std::string>> by_component;        // "shot-executor" -> {"k=v", ...}
  std::map<std::string, std::vector<std::string>> by_drone_component;  // "drone2/shot-executor" -> ...
  // `launch.*`, for cinefleet run itself: launch.layout (processes | per-drone | single) and launch.apart
  // (components that keep a process of their own), as YAML text.
  std::map<std::string, std::string> launch;

  // The --set arguments for one process (`drone` empty for the ground and the simulator).
  [[nodiscard]] std::vector<std::string> arguments(const std::string& component, const std::string& drone) const;
};

Result<RunSettings> route_settings(const Mission& mission, const std::vector<std::string>& sets);

// With ual.backend=mavlink in a simulated run, the simulator serves each drone's autopilot over MAVLink:
// drone i of the mission on UDP port 20000 + 50 * domain + i of loopback (runs on other domains do not
// meet), each drone's vehicle layer sending there. Settings given explicitly (simulator.mavlink.*,
// ual.mavlink.url) are kept. Nothing for the simulator backend.
Status serve_autopilots_over_mavlink(const Mission& mission, int domain, RunSettings& settings);

// A host file (deploy/hosts/*.yaml: what differs per host, in the components' own sections) as KEY=VALUE
// settings, in file order, to be routed like --set. A relative dds.profiles_file is taken from the host
// file's folder. Errors name the file.
Result<std::vector<std::string>> host_file_settings(const std::string& file);

}  // namespace cf::cli
