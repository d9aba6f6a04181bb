#pragma once
// Which processes a host runs. One machine runs them all; in a deployment the ground station runs the
// mission controller (and the event detector), each drone its own stack, and in simulation every host
// also runs a simulator of its own hardware: each drone host its vehicle, the ground the targets' GPS
// devices.
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/result.hpp"

namespace cf::cli {

inline constexpr const char* kAllHosts = "all";
inline constexpr const char* kGroundHost = "ground";

struct ComponentLaunch {
  std::string name;               // unique on the host: its log file is logs/NAME.log
  std::string exe;                // cinefleet-EXE
  std::vector<std::string> args;  // its own arguments (the common ones are added by the launcher)
  std::string drone;              // the drone it is on board (empty: ground)
  std::string serves{};           // a simulator standing for this drone's hardware (its DDS Security identity)
  // Hosted with others, the loop thread it shares with the components naming the same one (empty: its
  // own), set by group_into_processes: a drone's control chain shares one (ADR 0010).
  std::string thread{};
};

struct LaunchPaths {
  std::string mission;  // absolute, the file the components load
  std::string out;      // the run's output folder
  bool manual_events = false;
  bool discovery_server = false;  // this host serves DDS discovery (its host file has a discovery_server section)
  // One host: a simulator per drone (and one for the targets' devices), as on several hosts; with DDS
  // Security each writes only its own drone's topics, in the composed layouts each joins its drone's
  // process.
  bool simulator_per_drone = false;
  int dashboard_port = -1;  // >= 0: the ground runs the dashboard on this port (0: any free one)
};

// The processes of `host` (kAllHosts, kGroundHost or a drone id of the mission), in start order.
Result<std::vector<ComponentLaunch>> host_components(const Mission& mission, const std::string& host,
                                                     const LaunchPaths& paths);

// A drone's stack may fail like a real one (the ground notices and re-plans): the run goes on without
// it, and so it does without the simulator of that drone's hardware. The ground's processes and the
// simulator of the world may not.
// The dashboard neither: the director loses a screen, not the mission.
inline bool ends_the_run_when_it_dies(const ComponentLaunch& c) {
  return c.drone.empty() && c.serves.empty() && c.exe != "dashboard";
}

// How a host's components go into processes (ADR 0010): each its own (today's, and what the fault tests
// kill one by one), one process per drone stack (with the simulator of that drone's hardware) and one for
// the ground's (with the simulator of the targets' devices), or everything in one.
enum class Layout { Processes, PerDrone, Single };
Result<Layout> parse_layout(const std::string& name);
const char* to_string(Layout layout);

struct ProcessLaunch {
  std::string name;                         // its log is logs/NAME.log
  std::vector<ComponentLaunch> components;  // one: its own executable; several: cinefleet-host
  [[nodiscard]] bool ends_the_run_when_it_dies() const;
};

// The processes of `layout`, in start order. `apart`: components (by executable name, e.g.
// shot-executor) that keep a process of their own whatever the layout; so does the discovery server,
// whose participant is the server.
std::vector<ProcessLaunch> group_into_processes(const std::vector<ComponentLaunch>& components, Layout layout,
                                                const std::vector<std::string>& apart);

// Whose certificate the process uses under DDS Security: its drone's, or the ground's.
inline std::string security_identity(const ComponentLaunch& c) {
  if (!c.serves.empty()) return c.serves;
  return c.drone.empty() ? kGroundHost : c.drone;
}

}  // namespace cf::cli
