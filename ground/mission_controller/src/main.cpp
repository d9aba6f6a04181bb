// cinefleet-mission-controller: loads, plans and runs a mission from the ground station.
#include "cf/components/component_spec.hpp"

namespace cf::mission_controller {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::mission_controller::component_spec(), argc, argv);
}
