// The ual component as the kit starts it: alone (cinefleet-ual) or hosted with others.
#include "cf/components/component_spec.hpp"

#include "ual_component.hpp"

namespace cf::embedded {
std::string_view ual_defaults();
}

namespace cf::ual {

ComponentSpec component_spec() {
  return on_board_component<UalComponent>(
      "ual", "Vehicle abstraction layer: guarded flight calls, watchdog, vehicle state", embedded::ual_defaults());
}

}  // namespace cf::ual
