// cinefleet-ual: the vehicle abstraction layer of one drone.
#include "cf/components/component_spec.hpp"

namespace cf::ual {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::ual::component_spec(), argc, argv);
}
