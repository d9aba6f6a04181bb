// The collision-avoidance component as the kit starts it: alone (cinefleet-collision-avoidance) or hosted with others.
#include "cf/components/component_spec.hpp"

#include "collision_avoidance_component.hpp"

namespace cf::embedded {
std::string_view collision_avoidance_defaults();
}

namespace cf::avoidance {

ComponentSpec component_spec() {
  return on_board_component<CollisionAvoidanceComponent>(
      "collision-avoidance",
      "Predicts conflicts with the other drones and publishes the velocity that avoids them (ORCA)",
      embedded::collision_avoidance_defaults());
}

}  // namespace cf::avoidance
