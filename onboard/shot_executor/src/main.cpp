// cinefleet-shot-executor: drone and gimbal control of one drone's actions.
#include "cf/components/runner.hpp"
#include "shot_executor_component.hpp"

namespace cf::embedded {
std::string_view shot_executor_defaults();
}

int main(int argc, char** argv) {
  cf::ComponentMain main("shot-executor",
                         "Executes navigation and shooting actions: trailer reference, drone and gimbal control",
                         cf::embedded::shot_executor_defaults());
  std::string drone;
  main.cli().add_option("--drone", drone, "id of the drone")->required();
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    return std::unique_ptr<cf::Component>(new cf::executor::ShotExecutorComponent(ctx, drone));
  });
}
