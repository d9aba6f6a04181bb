// The visual-detector component as the kit starts it: alone (cinefleet-visual-detector) or hosted with others.
#include "cf/components/component_spec.hpp"

#include "visual_detector_component.hpp"

namespace cf::embedded {
std::string_view visual_detector_defaults();
}

namespace cf::vision {

ComponentSpec component_spec() {
  return {
      "visual-detector",
      "Finds target-like blobs (saturated colour) in a drone's camera images",
      embedded::visual_detector_defaults(),
      {
          {"drone", "id of the drone", true},
          {"snapshot", "keep the best frame with a detection, drawn, in this PNG", false},
      },
      [](ComponentContext& ctx, const ComponentArgs& args) -> Result<std::unique_ptr<Component>> {
        return std::unique_ptr<Component>(new VisualDetectorComponent(ctx, args.get("drone"), args.get("snapshot")));
      }};
}

}  // namespace cf::vision
