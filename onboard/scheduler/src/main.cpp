// cinefleet-scheduler: runs one drone's plan, synchronised with the fleet by events.
#include "cf/components/runner.hpp"
#include "scheduler_component.hpp"

namespace cf::embedded {
std::string_view scheduler_defaults();
}

int main(int argc, char** argv) {
  cf::ComponentMain main("scheduler", "Runs the drone's action list: go to start, wait for the event, shoot, next",
                         cf::embedded::scheduler_defaults());
  std::string drone;
  main.cli().add_option("--drone", drone, "id of the drone")->required();
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    return std::unique_ptr<cf::Component>(new cf::scheduler::SchedulerComponent(ctx, drone));
  });
}
