// cinefleet-dashboard: the director's dashboard, a web page served from the ground station.
#include "cf/components/component_spec.hpp"

namespace cf::dashboard {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::dashboard::component_spec(), argc, argv);
}
