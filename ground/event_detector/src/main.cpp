// cinefleet-event-detector: raises the mission's `auto` events when a target estimate reaches their point.
#include "cf/common/mission_loader.hpp"
#include "cf/components/runner.hpp"
#include "event_detector_component.hpp"

namespace cf::embedded {
std::string_view event_detector_defaults();
}

int main(int argc, char** argv) {
  cf::ComponentMain main("event-detector",
                         "Raises the mission's auto events (target reaches a point) from the target estimates",
                         cf::embedded::event_detector_defaults());
  std::string mission_file;
  main.cli().add_option("--mission", mission_file, "mission file (YAML)")->required();
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    auto mission = cf::load_valid_mission(mission_file);
    if (!mission) return mission.error();
    return std::unique_ptr<cf::Component>(new cf::event_detector::EventDetectorComponent(ctx, *mission));
  });
}
