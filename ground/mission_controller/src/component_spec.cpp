// The mission controller as the kit starts it: alone (cinefleet-mission-controller) or hosted with others.
#include "cf/components/component_spec.hpp"

#include <iostream>

#include "cf/common/mission/mission_loader.hpp"
#include "cf/mission_controller/planner_config.hpp"
#include "cf/planner/plan_json.hpp"
#include "mission_controller_component.hpp"

namespace cf::embedded {
std::string_view mission_controller_defaults();
}

namespace cf::mission_controller {
namespace {

// --plan-only: the plan the controller would send, with its warnings and conflicts.
int print_plan(const Config& config, const ComponentArgs& args) {
  const std::string& mission_file = args.get("mission");
  auto mission = load_valid_mission(mission_file);
  if (!mission) {
    std::cerr << mission.error().message << "\n";
    return 1;
  }
  ConfigReader r(config);
  const auto settings = planner_settings(r);
  if (auto st = r.status(); !st) {
    std::cerr << st.error().message << "\n";
    return 2;
  }
  const auto plan = planner::plan_mission(*mission, settings);
  if (!plan) {
    std::cerr << "cannot plan " << mission_file << ": " << plan.error().message << "\n";
    return 1;
  }
  const std::string format = args.get("plan-format");
  if (format == "json") {
    std::cout << planner::mission_plan_json(*mission, *plan).dump() << "\n";
    return 0;
  }
  if (!format.empty() && format != "text") {
    std::cerr << "--plan-format: " << format << " is not text or json\n";
    return 2;
  }
  std::cout << planner::summary(*mission, *plan);
  return 0;
}

}  // namespace

ComponentSpec component_spec() {
  return {"mission-controller",
          "Loads and plans a mission, sends the plans, raises events, follows the drones",
          embedded::mission_controller_defaults(),
          {{"mission", "mission file (YAML)", true},
           {"log", "mission log (JSON) to keep up to date", false},
           {"plan-format", "with --plan-only: text (default) or json", false}},
          [](ComponentContext& ctx, const ComponentArgs& args) -> Result<std::unique_ptr<Component>> {
            auto mission = load_valid_mission(args.get("mission"));
            if (!mission) return mission.error();
            return std::unique_ptr<Component>(new MissionControllerComponent(ctx, *mission, args.get("log")));
          },
          ComponentSpec::OfflineMode{
              "--plan-only", "plan the mission, print the plan, its warnings and conflicts, and exit", print_plan}};
}

}  // namespace cf::mission_controller
