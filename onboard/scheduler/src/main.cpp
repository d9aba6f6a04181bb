// cinefleet-scheduler: runs one drone's plan, synchronised with the fleet by events.
#include "cf/components/component_spec.hpp"

namespace cf::scheduler {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::scheduler::component_spec(), argc, argv);
}
