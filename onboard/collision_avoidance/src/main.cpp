// cinefleet-collision-avoidance: reactive avoidance of the other drones, on board one drone.
#include "cf/components/component_spec.hpp"

namespace cf::avoidance {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::avoidance::component_spec(), argc, argv);
}
