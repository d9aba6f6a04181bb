#pragma once
// Several components in one process (ADR 0010), like a ROS 2 component container or Cyber RT's
// mainboard: one DomainParticipant for all (samples between them are Fast DDS's intra-process
// deliveries), and each component with its own configuration, event loop on its own thread, timers,
// topics, QoS, partitions and log, exactly as when it runs alone.
//
//   cinefleet-host --domain D --epoch-ns E --rate R [--name NAME]
//       --component scheduler --drone drone1 [--as NAME] [--log-file FILE] [--config FILE]... [--set K=V]...
//       --component ual --drone drone1 ...
//
// A component's options after its --component are those of its own executable, with --config and --set
// for its configuration alone, --as for its name in the logs (default: NAME-DRONE, or NAME), and --log-file
// for its log file (default: stderr). The components must agree on their dds.* settings: one participant
// has one QoS file, one set of peers, one identity.
#include <vector>

#include "cf/components/component_spec.hpp"

namespace cf {

// The main() of cinefleet-host: `registry` is every component it can host. Returns only when it ends
// before its participant exists (bad options); otherwise ends the process in exit_without_leaving.
int run_host(const std::vector<ComponentSpec>& registry, int argc, char** argv);

}  // namespace cf
