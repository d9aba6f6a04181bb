// cinefleet-target-tracker: filtered estimates of the actual targets, on board one drone.
#include "cf/components/component_spec.hpp"

namespace cf::tracker {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::tracker::component_spec(), argc, argv);
}
