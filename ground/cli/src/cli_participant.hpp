#pragma once
// The participant of a CLI command, and names of the states it prints.
#include <memory>
#include <string>

#include "cf/common/result.hpp"
#include "cf/components/participant.hpp"
#include "dds_tools.hpp"

namespace cf::cli {

Result<std::unique_ptr<Participant>> make_participant(
    const DdsOptions& o, const std::string& name,
    eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);

// A second participant, for a command that must discover everyone at once (the director's alarm and
// events), created once the command's own is up and kept until the command ends. Fast DDS 2.9.1 sends a
// new participant's first announcement before it listens, and a loaded machine makes it miss the
// answers every participant sends back at once (ADR 0009): it then discovers each one at that one's next
// periodic announcement, up to a second later. A participant that appears afterwards makes every one
// announce itself again at once, to every initial peer's port, the command's own included. SIMPLE
// discovery only (a discovery server answers its clients itself), not with DDS Security (one identity,
// one participant). Null when not needed or when it cannot be made (the command goes on without it).
std::unique_ptr<Participant> prompt_discovery(const DdsOptions& o, const std::string& name);

const char* mission_state_name(int s);
const char* scheduler_state_name(int s);
const char* flight_state_name(int s);

}  // namespace cf::cli
