// cinefleet-shot-executor: drone and gimbal control of one drone's actions.
#include "cf/components/component_spec.hpp"

namespace cf::executor {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::executor::component_spec(), argc, argv);
}
