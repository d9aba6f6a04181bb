// cinefleet-visual-detector: finds target-like blobs in one drone's camera images.
#include "cf/components/component_spec.hpp"

namespace cf::vision {
ComponentSpec component_spec();
}

int main(int argc, char** argv) {
  return cf::run_component(cf::vision::component_spec(), argc, argv);
}
