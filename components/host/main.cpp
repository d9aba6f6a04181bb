// cinefleet-host: any set of components in one process (ADR 0010). The one place that knows them all.
#include "cf/components/component_host.hpp"

namespace cf {
namespace mission_controller {
ComponentSpec component_spec();
}
namespace event_detector {
ComponentSpec component_spec();
}
namespace sim {
ComponentSpec component_spec();
}
namespace ual {
ComponentSpec component_spec();
}
namespace tracker {
ComponentSpec component_spec();
}
namespace executor {
ComponentSpec component_spec();
}
namespace scheduler {
ComponentSpec component_spec();
}
namespace avoidance {
ComponentSpec component_spec();
}
namespace vision {
ComponentSpec component_spec();
}
}  // namespace cf

int main(int argc, char** argv) {
  const std::vector<cf::ComponentSpec> registry{cf::mission_controller::component_spec(),
                                                cf::event_detector::component_spec(),
                                                cf::sim::component_spec(),
                                                cf::ual::component_spec(),
                                                cf::tracker::component_spec(),
                                                cf::executor::component_spec(),
                                                cf::scheduler::component_spec(),
                                                cf::avoidance::component_spec(),
                                                cf::vision::component_spec()};
  return cf::run_host(registry, argc, argv);
}
