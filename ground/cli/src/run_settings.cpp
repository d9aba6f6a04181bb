#include "run_settings.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <utility>

namespace cf::cli {
namespace {

struct ComponentSections {
  const char* component;
  std::vector<std::string> sections;
  bool per_drone;
};

const std::array<ComponentSections, 11>& components() {
  static const std::array<ComponentSections, 11> table{{
      {"discovery-server", {"discovery_server"}, false},
      {"simulator", {"simulator"}, false},
      {"mission-controller", {"mission_controller", "planner"}, false},
      {"event-detector", {"event_detector"}, false},
      {"ual", {"ual"}, true},
      {"target-tracker", {"target_tracker"}, true},
      {"shot-executor", {"shot_executor"}, true},
      {"scheduler", {"scheduler"}, true},
      {"collision-avoidance", {"collision_avoidance"}, true},
      {"visual-detector", {"visual_detector"}, true},
      {"dashboard", {"dashboard"}, false},
  }};
  return table;
}

}  // namespace

std::vector<std::string> RunSettings::arguments(const std::string& component, const std::string& drone) const {
  std::vector<std::string> out;
  auto add = [&](const std::map<std::string, std::vector<std::string>>& from, const std::string& key) {
    if (const auto it = from.find(key); it != from.end()) {
      for (const auto& s : it->second) out.insert(out.end(), {"--set", s});
    }
  };
  add(by_component, "*");
  add(by_component, component);
  if (!drone.empty()) {
    add(by_drone_component, drone + "/*");
    add(by_drone_component, drone + "/" + component);
  }
  return out;
}

Result<RunSettings> route_settings(const Mission& mission, const std::vector<std::string>& sets) {
  RunSettings out;
  for (const auto& arg : sets) {
    const auto fail = [&](const std::string& why) {
      std::string message = "--set ";
      message += arg;
      message += ": ";
      message += why;
      return Error{message};
    };
    std::string setting = arg;
    std::string drone;
    const auto colon = arg.find(':');
    const auto equals = arg.find('=');
    if (equals == std::string::npos) return fail("expected [DRONE:]KEY=VALUE");
    if (colon != std::string::npos && colon < equals) {
      drone = arg.substr(0, colon);
      setting = arg.substr(colon + 1);
      const bool known =
          std::any_of(mission.drones.begin(), mission.drones.end(), [&](const DroneSpec& d) { return d.id == drone; });
      if (!known) return fail("the mission has no drone '" + drone + "'");
    }
    const std::string key = setting.substr(0, setting.find('='));
    const std::string section = key.substr(0, key.find('.'));
    if (section == key || key.empty()) return fail("expected a dotted key, e.g. shot_executor.vision.enabled");
    if (section == "launch") {
      if (!drone.empty()) return fail("launch settings are the host's, not a drone's: drop '" + drone + ":'");
      const std::string name = key.substr(key.find('.') + 1);
      if (name != "layout" && name != "apart") return fail("launch has layout and apart, not '" + name + "'");
      out.launch[name] = setting.substr(setting.find('=') + 1);
      continue;
    }
    if (section == "dds" || section == "log") {
      (drone.empty() ? out.by_component["*"] : out.by_drone_component[drone + "/*"]).push_back(setting);
      continue;
    }
    const auto& table = components();
    const auto* c = std::find_if(table.begin(), table.end(), [&](const ComponentSections& cs) {
      return std::find(cs.sections.begin(), cs.sections.end(), section) != cs.sections.end();
    });
    if (c == table.end()) return fail("no component reads the section '" + section + "'");
    if (!drone.empty() && !c->per_drone) {
      return fail(std::string("the ") + c->component + " is not a drone's component: drop '" + drone + ":'");
    }
    (drone.empty() ? out.by_component[c->component] : out.by_drone_component[drone + "/" + c->component])
        .push_back(setting);
  }
  return out;
}

namespace {

// The value the last of `sets` gives `key`, or nothing.
std::optional<std::string> last_value(const std::vector<std::string>& sets, const std::string& key) {
  std::optional<std::string> out;
  for (const auto& s : sets) {
    if (s.rfind(key + "=", 0) == 0) out = s.substr(key.size() + 1);
  }
  return out;
}

}  // namespace

Status serve_autopilots_over_mavlink(const Mission& mission, int domain, RunSettings& settings) {
  const auto& ual = settings.by_component["ual"];
  if (last_value(ual, "ual.backend").value_or("simulator") != "mavlink") return {};
  constexpr int kPortsPerDomain = 50;
  if (mission.drones.size() > kPortsPerDomain) {
    return make_error("ual.backend=mavlink: a simulated run serves at most " + std::to_string(kPortsPerDomain) +
                      " autopilots, the mission has " + std::to_string(mission.drones.size()) + " drones");
  }
  auto& simulator = settings.by_component["simulator"];
  const int base = 20000 + kPortsPerDomain * domain;
  std::vector<std::string> served;
  if (!last_value(simulator, "simulator.mavlink.enabled")) served.push_back("simulator.mavlink.enabled=true");
  const auto given_base = last_value(simulator, "simulator.mavlink.base_port");
  if (!given_base) served.push_back("simulator.mavlink.base_port=" + std::to_string(base));
  simulator.insert(simulator.begin(), served.begin(), served.end());
  const int first = given_base ? std::atoi(given_base->c_str()) : base;
  if (last_value(ual, "ual.mavlink.url")) return {};
  for (std::size_t i = 0; i < mission.drones.size(); ++i) {
    auto& own = settings.by_drone_component[mission.drones[i].id + "/ual"];
    if (last_value(own, "ual.mavlink.url")) continue;
    own.insert(own.begin(), "ual.mavlink.url=udpout://127.0.0.1:" + std::to_string(first + static_cast<int>(i)));
  }
  return {};
}

namespace {

void flatten(const YAML::Node& node, const std::string& key, std::vector<std::pair<std::string, YAML::Node>>& out) {
  if (!node.IsMap()) {
    out.emplace_back(key, node);
    return;
  }
  for (const auto& kv : node) flatten(kv.second, (key.empty() ? "" : key + ".") + kv.first.as<std::string>(), out);
}

}  // namespace

Result<std::vector<std::string>> host_file_settings(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    return make_error("host file " + file + ": " + e.what());
  }
  std::vector<std::pair<std::string, YAML::Node>> leaves;
  if (!root.IsNull()) flatten(root, "", leaves);
  std::vector<std::string> out;
  for (auto& [key, value] : leaves) {
    if (key == "dds.profiles_file" && value.IsScalar() && !value.as<std::string>().empty()) {
      const std::filesystem::path p(value.as<std::string>());
      value =
          YAML::Node(p.is_absolute() ? p.string()
                                     : (std::filesystem::absolute(file).parent_path() / p).lexically_normal().string());
    }
    YAML::Emitter flow;
    flow << YAML::Flow << value;
    out.push_back(key + "=" + flow.c_str());
  }
  return out;
}

}  // namespace cf::cli
