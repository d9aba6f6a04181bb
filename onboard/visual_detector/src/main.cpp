// cinefleet-visual-detector: finds target-like blobs in one drone's camera images.
#include "cf/components/runner.hpp"
#include "visual_detector_component.hpp"

namespace cf::embedded {
std::string_view visual_detector_defaults();
}

int main(int argc, char** argv) {
  cf::ComponentMain main("visual-detector", "Finds target-like blobs (saturated colour) in a drone's camera images",
                         cf::embedded::visual_detector_defaults());
  std::string drone;
  std::string snapshot;
  main.cli().add_option("--drone", drone, "id of the drone")->required();
  main.cli().add_option("--snapshot", snapshot, "keep the best frame with a detection, drawn, in this PNG");
  return main.run(argc, argv, [&](cf::ComponentContext& ctx) -> cf::Result<std::unique_ptr<cf::Component>> {
    return std::unique_ptr<cf::Component>(new cf::vision::VisualDetectorComponent(ctx, drone, snapshot));
  });
}
