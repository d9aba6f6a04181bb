// The scheduler component as the kit starts it: alone (cinefleet-scheduler) or hosted with others.
#include "cf/components/component_spec.hpp"

#include "scheduler_component.hpp"

namespace cf::embedded {
std::string_view scheduler_defaults();
}

namespace cf::scheduler {

ComponentSpec component_spec() {
  return on_board_component<SchedulerComponent>(
      "scheduler", "Runs the drone's action list: go to start, wait for the event, shoot, next",
      embedded::scheduler_defaults());
}

}  // namespace cf::scheduler
