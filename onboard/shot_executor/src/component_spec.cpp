// The shot-executor component as the kit starts it: alone (cinefleet-shot-executor) or hosted with others.
#include "cf/components/component_spec.hpp"

#include "shot_executor_component.hpp"

namespace cf::embedded {
std::string_view shot_executor_defaults();
}

namespace cf::executor {

ComponentSpec component_spec() {
  return on_board_component<ShotExecutorComponent>(
      "shot-executor", "Executes navigation and shooting actions: trailer reference, drone and gimbal control",
      embedded::shot_executor_defaults());
}

}  // namespace cf::executor
