#include "cli_participant.hpp"

namespace cf::cli {

namespace dds = eprosima::fastdds::dds;

Result<std::unique_ptr<Participant>> make_participant(const DdsOptions& o, const std::string& name,
                                                      dds::DomainParticipantListener* listener) {
  Participant::Options po;
  po.domain = o.domain;
  po.name = name;
  po.profiles_file = o.profiles_file;
  po.initial_peers = o.initial_peers;
  po.discovery_servers = o.discovery_servers;
  po.security_dir = o.security_dir;
  po.security_identity = o.security_identity;
  po.listener = listener;
  po.leave_with_process = true;  // main() ends a DDS command in exit_without_leaving (ADR 0010)
  return Participant::create(po);
}

std::unique_ptr<Participant> prompt_discovery(const DdsOptions& o, const std::string& name) {
  if (!o.discovery_servers.empty() || !o.security_dir.empty()) return nullptr;
  auto p = make_participant(o, name + "-prompt");
  return p ? std::move(*p) : nullptr;
}

const char* mission_state_name(int s) {
  static const char* names[] = {"loading", "planned", "running", "completed", "failed"};
  return s >= 0 && s < 5 ? names[s] : "?";
}

const char* scheduler_state_name(int s) {
  static const char* names[] = {"idle", "running", "completed", "rejected", "emergency"};
  return s >= 0 && s < 5 ? names[s] : "?";
}

const char* flight_state_name(int s) {
  static const char* names[] = {"landed-disarmed", "landed-armed", "taking-off", "flying-auto", "landing", "emergency"};
  return s >= 0 && s < 6 ? names[s] : "?";
}

}  // namespace cf::cli
