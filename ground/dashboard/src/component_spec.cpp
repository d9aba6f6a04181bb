// The dashboard as the kit starts it (cinefleet-dashboard).
#include "cf/components/component_spec.hpp"

#include "cf/common/mission/mission_loader.hpp"
#include "dashboard_component.hpp"

namespace cf::embedded {
std::string_view dashboard_defaults();
}

namespace cf::dashboard {

ComponentSpec component_spec() {
  return {"dashboard",
          "The director's dashboard: the fleet on a map, the events and alarms, in a browser (DDS in, HTTP out)",
          embedded::dashboard_defaults(),
          {{"mission", "mission file (YAML)", true}},
          [](ComponentContext& ctx, const ComponentArgs& args) -> Result<std::unique_ptr<Component>> {
            auto mission = load_valid_mission(args.get("mission"));
            if (!mission) return mission.error();
            return std::unique_ptr<Component>(new DashboardComponent(ctx, *mission));
          }};
}

}  // namespace cf::dashboard
