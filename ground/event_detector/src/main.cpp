// cinefleet-event-detector: raises the mission's `auto` events when a target estimate reaches their point.
#include "cf/components/component_spec.hpp"

namespace cf::event_detector {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::event_detector::component_spec(), argc, argv);
}
