#include "component_startup.hpp"

#include "cf/common/log.hpp"

namespace cf {

Result<Participant::Options> participant_options(const Config& config, const std::string& name, int domain) {
  ConfigReader kit(config);
  Participant::Options o;
  o.domain = domain;
  o.name = name;
  o.profiles_file = kit.get<std::string>("dds.profiles_file");
  o.participant_profile = kit.get<std::string>("dds.participant_profile");
  o.initial_peers = kit.get<std::vector<std::string>>("dds.initial_peers");
  o.discovery_servers = kit.get<std::vector<std::string>>("dds.discovery_servers");
  o.security_dir = kit.get<std::string>("dds.security.dir");
  o.security_identity = kit.get<std::string>("dds.security.identity");
  o.leave_with_process = true;  // the process ends in exit_without_leaving (ADR 0010)
  if (auto st = kit.status(); !st) return st.error();
  return o;
}

// Information, not a warning: a few ticks of a 4x run miss a 5 ms slot on any machine, and the worst is
// usually at start-up, while every participant discovers every other.
void log_lateness(const EventLoop::Lateness& l, double rate) {
  if (l.periodic_ticks == 0) return;
  const double worst_wall_ms = 1000.0 * l.worst / rate;
  if (l.late_ticks == 0) {
    spdlog::info("timers: {} periodic ticks, none more than a period late (worst {:.0f} ms wall)", l.periodic_ticks,
                 worst_wall_ms);
  } else {
    spdlog::info(
        "timers: {} of {} periodic ticks more than a period late (worst {:.3f} s of mission time, {:.0f} ms wall, at "
        "mission time {:.1f})",
        l.late_ticks, l.periodic_ticks, l.worst, worst_wall_ms, l.worst_at);
  }
}

}  // namespace cf
