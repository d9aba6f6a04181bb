// cinefleet-collision-avoidance: reactive avoidance of the other drones, on board one drone.
#include "cf/components/runner.hpp"
#include "collision_avoidance_component.hpp"

namespace cf::embedded {
std::string_view collision_avoidance_defaults();
}

int main(int argc, char** argv) {
  cf::ComponentMain main("collision-avoidance",
                         "Predicts conflicts with the other drones and publishes the velocity that avoids them (ORCA)",
                         cf::embedded::collision_avoidance_defaults());
  std::string drone;
  main.cli().add_option("--drone", drone, "id of the drone this component runs on")->required();
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    return std::unique_ptr<cf::Component>(new cf::avoidance::CollisionAvoidanceComponent(ctx, drone));
  });
}
