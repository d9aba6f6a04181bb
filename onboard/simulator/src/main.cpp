// cinefleet-simulator: the built-in simulator (vehicles, gimbals, cameras, targets with GPS devices).
#include <iostream>

#include "cf/common/mission_loader.hpp"
#include "cf/components/runner.hpp"
#include "simulator_component.hpp"

namespace cf::embedded {
std::string_view simulator_defaults();
}

int main(int argc, char** argv) {
  cf::ComponentMain main("simulator", "Simulates the drones, gimbals, cameras and targets of a mission",
                         cf::embedded::simulator_defaults());
  std::string mission_file;
  std::string truth_dir;
  main.cli().add_option("--mission", mission_file, "mission file (YAML)")->required();
  main.cli().add_option("--truth-dir", truth_dir, "folder for the ground-truth CSV files (none if empty)");
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    auto mission = cf::load_valid_mission(mission_file);
    if (!mission) return mission.error();
    return std::unique_ptr<cf::Component>(new cf::sim::SimulatorComponent(ctx, *mission, truth_dir));
  });
}
