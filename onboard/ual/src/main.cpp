// cinefleet-ual: the vehicle abstraction layer of one drone.
#include "cf/components/runner.hpp"
#include "ual_component.hpp"

namespace cf::embedded {
std::string_view ual_defaults();
}

int main(int argc, char** argv) {
  cf::ComponentMain main("ual", "Vehicle abstraction layer: guarded flight calls, watchdog, vehicle state",
                         cf::embedded::ual_defaults());
  std::string drone;
  main.cli().add_option("--drone", drone, "id of the drone this layer drives")->required();
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    return std::unique_ptr<cf::Component>(new cf::ual::UalComponent(ctx, drone));
  });
}
