// The event detector as the kit starts it: alone (cinefleet-event-detector) or hosted with others.
#include "cf/components/component_spec.hpp"

#include "cf/common/mission/mission_loader.hpp"
#include "event_detector_component.hpp"

namespace cf::embedded {
std::string_view event_detector_defaults();
}

namespace cf::event_detector {

ComponentSpec component_spec() {
  return {"event-detector",
          "Raises the mission's auto events (target reaches a point) from the target estimates",
          embedded::event_detector_defaults(),
          {{"mission", "mission file (YAML)", true}},
          [](ComponentContext& ctx, const ComponentArgs& args) -> Result<std::unique_ptr<Component>> {
            auto mission = load_valid_mission(args.get("mission"));
            if (!mission) return mission.error();
            return std::unique_ptr<Component>(new EventDetectorComponent(ctx, *mission));
          }};
}

}  // namespace cf::event_detector
