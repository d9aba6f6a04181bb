// The simulator as the kit starts it: alone (cinefleet-simulator) or hosted with others.
#include "cf/components/component_spec.hpp"

#include "cf/common/mission/mission_loader.hpp"
#include "simulator_component.hpp"

namespace cf::embedded {
std::string_view simulator_defaults();
}

namespace cf::sim {

ComponentSpec component_spec() {
  return {"simulator",
          "Simulates the drones, gimbals, cameras and targets of a mission",
          embedded::simulator_defaults(),
          {{"mission", "mission file (YAML)", true},
           {"truth-dir", "folder for the ground-truth CSV files (none if empty)", false}},
          [](ComponentContext& ctx, const ComponentArgs& args) -> Result<std::unique_ptr<Component>> {
            auto mission = load_valid_mission(args.get("mission"));
            if (!mission) return mission.error();
            return std::unique_ptr<Component>(new SimulatorComponent(ctx, *mission, args.get("truth-dir")));
          }};
}

}  // namespace cf::sim
