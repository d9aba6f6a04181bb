#include "host_layout.hpp"

#include <algorithm>
#include <iterator>

namespace cf::cli {
namespace {

bool has_auto_event(const Mission& m) {
  return std::any_of(m.events.begin(), m.events.end(), [](const EventSpec& e) { return e.automatic; });
}

// Camera images are rendered and searched only when a target is to be seen (source visual or gps+visual).
bool uses_vision(const Mission& m) {
  return std::any_of(m.targets.begin(), m.targets.end(),
                     [](const TargetSpec& t) { return t.source != TargetSource::Gps; });
}

void add_drone_stack(const Mission& mission, const DroneSpec& d, const LaunchPaths& paths,
                     std::vector<ComponentLaunch>& out) {
  for (const std::string exe : {"ual", "target-tracker", "shot-executor", "scheduler", "collision-avoidance"}) {
    out.push_back({exe + "-" + d.id, exe, {"--drone", d.id}, d.id});
  }
  if (uses_vision(mission)) {
    out.push_back({"visual-detector-" + d.id,
                   "visual-detector",
                   {"--drone", d.id, "--snapshot", paths.out + "/camera-" + d.id + ".png"},
                   d.id});
  }
}

void add_ground(const Mission& mission, const LaunchPaths& paths, std::vector<ComponentLaunch>& out) {
  out.push_back({"mission-controller",
                 "mission-controller",
                 {"--mission", paths.mission, "--log", paths.out + "/mission_log.json", "--set",
                  std::string("mission_controller.schedule_events=") + (paths.manual_events ? "false" : "true")},
                 ""});
  if (has_auto_event(mission)) out.push_back({"event-detector", "event-detector", {"--mission", paths.mission}, ""});
  if (paths.dashboard_port >= 0) {
    out.push_back({"dashboard",
                   "dashboard",
                   {"--mission", paths.mission, "--set", "dashboard.port=" + std::to_string(paths.dashboard_port),
                    "--set", "dashboard.recordings_dir=" + paths.out},
                   ""});
  }
}

}  // namespace

Result<std::vector<ComponentLaunch>> host_components(const Mission& mission, const std::string& host,
                                                     const LaunchPaths& paths) {
  std::vector<ComponentLaunch> out;
  if (paths.discovery_server)
    out.push_back({"discovery-server", "discovery-server", {}, ""});  // first: the others ask it
  const std::vector<std::string> sim{"--mission", paths.mission, "--truth-dir", paths.out};
  auto simulator = [&](const std::string& name, const std::string& vehicles, bool target_devices) {
    auto args = sim;
    args.insert(args.end(), {"--set", "simulator.vehicles=" + vehicles, "--set",
                             std::string("simulator.target_devices=") + (target_devices ? "true" : "false")});
    const bool one_drone = vehicles != "all" && vehicles != "none";
    out.push_back({name, "simulator", args, "", one_drone ? vehicles : ""});
  };
  if (host == kAllHosts && paths.simulator_per_drone) {
    simulator("simulator-ground", "none", true);
    for (const auto& d : mission.drones) simulator("simulator-" + d.id, d.id, false);
    add_ground(mission, paths, out);
    for (const auto& d : mission.drones) add_drone_stack(mission, d, paths, out);
    return out;
  }
  if (host == kAllHosts) {
    simulator("simulator", "all", true);
    add_ground(mission, paths, out);
    for (const auto& d : mission.drones) add_drone_stack(mission, d, paths, out);
    return out;
  }
  if (host == kGroundHost) {
    simulator("simulator-ground", "none", true);
    add_ground(mission, paths, out);
    return out;
  }
  const auto* d = mission.drone(host);
  if (d == nullptr) {
    std::string known;
    for (const auto& x : mission.drones) known += " " + x.id;
    return make_error("--host " + host + ": not 'all', 'ground' or a drone of mission " + mission.id +
                      " (its drones:" + known + ")");
  }
  simulator("simulator-" + d->id, d->id, false);
  add_drone_stack(mission, *d, paths, out);
  return out;
}

Result<Layout> parse_layout(const std::string& name) {
  if (name == "processes") return Layout::Processes;
  if (name == "per-drone") return Layout::PerDrone;
  if (name == "single") return Layout::Single;
  return make_error("layout '" + name + "': expected processes, per-drone or single");
}

const char* to_string(Layout layout) {
  switch (layout) {
    case Layout::Processes:
      return "processes";
    case Layout::PerDrone:
      return "per-drone";
    case Layout::Single:
      return "single";
  }
  return "?";
}

bool ProcessLaunch::ends_the_run_when_it_dies() const {
  return std::any_of(components.begin(), components.end(),
                     [](const ComponentLaunch& c) { return cli::ends_the_run_when_it_dies(c); });
}

std::vector<ProcessLaunch> group_into_processes(const std::vector<ComponentLaunch>& components, Layout layout,
                                                const std::vector<std::string>& apart) {
  // The process each component goes into: its own name when alone.
  const auto process_of = [&](const ComponentLaunch& c) -> std::string {
    // The discovery server's participant is the server; the dashboard serves HTTP: neither is hosted.
    const bool alone = layout == Layout::Processes || c.exe == "discovery-server" || c.exe == "dashboard" ||
                       std::find(apart.begin(), apart.end(), c.exe) != apart.end();
    if (alone) return c.name;
    if (layout == Layout::Single) return "cinefleet";
    if (!c.drone.empty()) return c.drone;
    if (!c.serves.empty()) return c.serves;  // a drone's simulator: its hardware, on board
    return kGroundHost;                      // the ground's components, and the simulator of the world
  };
  // The loop thread each shares (ADR 0010): a drone's control chain and the simulator of its hardware
  // share the drone's. Apart, on threads of their own: the detector (it searches every camera image), a
  // simulator that renders camera images (a render must not delay a control tick), a preview's
  // simulators (at 40x their 100 Hz physics is a tick every 250 us of wall time) and the ground's.
  const bool renders = std::any_of(components.begin(), components.end(),
                                   [](const ComponentLaunch& c) { return c.exe == "visual-detector"; });
  const auto thread_of = [&](const ComponentLaunch& c) -> std::string {
    if (c.exe == "visual-detector") return {};
    if (c.exe == "simulator") return renders || layout == Layout::Single ? std::string() : c.serves;
    return c.drone;
  };
  std::vector<ProcessLaunch> out;
  for (const auto& c : components) {
    const std::string name = process_of(c);
    auto it = std::find_if(out.begin(), out.end(), [&](const ProcessLaunch& p) { return p.name == name; });
    if (it == out.end()) {
      out.push_back({name, {}});
      it = std::prev(out.end());
    }
    it->components.push_back(c);
    it->components.back().thread = layout == Layout::Processes ? std::string() : thread_of(c);
  }
  // A process of one component is that component's: its own executable, its log where it would be alone.
  for (auto& p : out) {
    if (p.components.size() == 1) p.name = p.components.front().name;
  }
  return out;
}

}  // namespace cf::cli
