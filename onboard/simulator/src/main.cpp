// cinefleet-simulator: the built-in simulator (vehicles, gimbals, cameras, targets with GPS devices).
#include "cf/components/component_spec.hpp"

namespace cf::sim {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::sim::component_spec(), argc, argv);
}
