#pragma once
// What `cinefleet replay` publishes from a recording and when: the channels a recorder wrote from DDS
// (their metadata names the topic, type and partition; the derived Foxglove channels are not DDS
// topics), chosen by patterns, and each message's moment at a replay speed.
#include <cstdint>
#include <string>
#include <vector>

#include "cf/common/mcap/mcap_records.hpp"

namespace cf::recorder {

struct ReplayChannel {
  std::uint16_t channel_id = 0;
  std::string channel;    // "/drone1/onboard/vehicle_state"
  std::string dds_topic;  // "onboard/vehicle_state"
  std::string dds_type;
  std::string partition;  // "" for the fleet's default partition
};

// A pattern (shell glob: `*`, `?`, `[...]`) matches a channel's DDS topic ("cinefleet/fleet_state",
// "onboard/*") or its channel name ("/drone1/*").
bool replay_matches(const std::string& pattern, const ReplayChannel& c);

// The recording's DDS channels that match any of `patterns` (all of them when there are none).
std::vector<ReplayChannel> replay_channels(const std::vector<mcap::Channel>& channels,
                                           const std::vector<std::string>& patterns);

// When a message logged at `log_time` goes out, in ns after the replay's start: the recording's own
// spacing from its first message, divided by the speed.
std::uint64_t replay_offset_ns(std::uint64_t log_time, std::uint64_t first_log_time, double speed);

}  // namespace cf::recorder
