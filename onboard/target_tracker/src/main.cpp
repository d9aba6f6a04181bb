// cinefleet-target-tracker: filtered estimates of the actual targets, on board one drone.
#include "cf/components/runner.hpp"
#include "target_tracker_component.hpp"

namespace cf::embedded {
std::string_view target_tracker_defaults();
}

int main(int argc, char** argv) {
  cf::ComponentMain main("target-tracker", "Fuses target GPS fixes into estimates (Kalman filter, constant velocity)",
                         cf::embedded::target_tracker_defaults());
  std::string drone;
  main.cli().add_option("--drone", drone, "id of the drone this tracker runs on")->required();
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    return std::unique_ptr<cf::Component>(new cf::tracker::TargetTrackerComponent(ctx, drone));
  });
}
