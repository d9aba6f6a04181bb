// cinefleet-mission-controller: loads, plans and runs a mission from the ground station.
#include <iostream>

#include "cf/common/mission_loader.hpp"
#include "cf/components/runner.hpp"
#include "cf/mission_controller/planner_config.hpp"
#include "mission_controller_component.hpp"

namespace cf::embedded {
std::string_view mission_controller_defaults();
}

int main(int argc, char** argv) {
  cf::ComponentMain main("mission-controller",
                         "Loads and plans a mission, sends the plans, raises events, follows the drones",
                         cf::embedded::mission_controller_defaults());
  std::string mission_file;
  std::string log_file;
  main.cli().add_option("--mission", mission_file, "mission file (YAML)")->required();
  main.cli().add_option("--log", log_file, "mission log (JSON) to keep up to date");
  main.add_offline_mode("--plan-only", "plan the mission, print the plan, its warnings and conflicts, and exit",
                        [&](const cf::Config& config) {
                          auto mission = cf::load_valid_mission(mission_file);
                          if (!mission) {
                            std::cerr << mission.error().message << "\n";
                            return 1;
                          }
                          cf::ConfigReader r(config);
                          const auto settings = cf::mission_controller::planner_settings(r);
                          if (auto st = r.status(); !st) {
                            std::cerr << st.error().message << "\n";
                            return 2;
                          }
                          const auto plan = cf::planner::plan_mission(*mission, settings);
                          if (!plan) {
                            std::cerr << "cannot plan " << mission_file << ": " << plan.error().message << "\n";
                            return 1;
                          }
                          std::cout << cf::planner::summary(*mission, *plan);
                          return 0;
                        });
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    auto mission = cf::load_valid_mission(mission_file);
    if (!mission) return mission.error();
    return std::unique_ptr<cf::Component>(
        new cf::mission_controller::MissionControllerComponent(ctx, *mission, log_file));
  });
}
