// The target-tracker component as the kit starts it: alone (cinefleet-target-tracker) or hosted with others.
#include "cf/components/component_spec.hpp"

#include "target_tracker_component.hpp"

namespace cf::embedded {
std::string_view target_tracker_defaults();
}

namespace cf::tracker {

ComponentSpec component_spec() {
  return on_board_component<TargetTrackerComponent>(
      "target-tracker", "Fuses target GPS fixes into estimates (Kalman filter, constant velocity)",
      embedded::target_tracker_defaults());
}

}  // namespace cf::tracker
