#include "cf/recorder/replay_selection.hpp"

#include <fnmatch.h>

#include <cmath>

namespace cf::recorder {

bool replay_matches(const std::string& pattern, const ReplayChannel& c) {
  return fnmatch(pattern.c_str(), c.dds_topic.c_str(), 0) == 0 || fnmatch(pattern.c_str(), c.channel.c_str(), 0) == 0;
}

std::vector<ReplayChannel> replay_channels(const std::vector<mcap::Channel>& channels,
                                           const std::vector<std::string>& patterns) {
  std::vector<ReplayChannel> out;
  for (const auto& ch : channels) {
    const auto topic = ch.metadata.find("dds_topic");
    const auto type = ch.metadata.find("dds_type");
    if (topic == ch.metadata.end() || type == ch.metadata.end() || ch.message_encoding != "cdr") continue;
    const auto partition = ch.metadata.find("dds_partition");
    ReplayChannel c{ch.id, ch.topic, topic->second, type->second,
                    partition == ch.metadata.end() ? std::string() : partition->second};
    bool chosen = patterns.empty();
    for (const auto& p : patterns) chosen = chosen || replay_matches(p, c);
    if (chosen) out.push_back(std::move(c));
  }
  return out;
}

std::uint64_t replay_offset_ns(std::uint64_t log_time, std::uint64_t first_log_time, double speed) {
  if (log_time <= first_log_time || speed <= 0.0) return 0;
  return static_cast<std::uint64_t>(std::llround(static_cast<double>(log_time - first_log_time) / speed));
}

}  // namespace cf::recorder
