#pragma once
// What a recording holds (`cinefleet info`): its topics with their counts, rates and longest gaps, its
// span, and whether it is whole (summary and index) or was cut short.
#include <string>
#include <vector>

#include "cf/common/result.hpp"

namespace cf::recorder {

struct ChannelInfo {
  std::string topic;
  std::string schema;
  std::uint64_t messages = 0;
  double first = 0.0, last = 0.0;  // s since the epoch (log time)
  double rate = 0.0;               // messages per second over its own span
  double longest_gap = 0.0;        // s between two of its messages in a row
  double gap_at = 0.0;             // s into the recording where that gap began
  // The writers' sequence numbers (DDS counts each writer's samples from 1): the first recorded says how
  // many went out before the recorder matched the writer, a skip inside is a sample lost on the way. Only
  // for a channel of one writer: a number that goes back is another writer's, and the channel is not
  // accounted (`sequence_restarts` > 0).
  std::uint64_t first_sequence = 0, last_sequence = 0;
  std::uint64_t sequence_skipped = 0;
  std::uint64_t sequence_restarts = 0;
};

struct RecordingInfo {
  std::string file;
  std::uint64_t bytes = 0;
  bool indexed = false;  // a summary the footer points at (a whole file)
  std::string cut;       // why the data section ended early ("" when whole)
  std::uint64_t messages = 0, chunks = 0;
  double start = 0.0, end = 0.0;  // s since the epoch
  std::vector<ChannelInfo> channels;
};

// What the channels' sequence numbers say was lost between the writers and the recording.
struct Losses {
  std::uint64_t samples = 0;    // skipped in the sequences of channels of one writer
  std::size_t channels = 0;     // channels with a skip
  std::size_t accounted = 0;    // channels of one writer
  std::size_t unaccounted = 0;  // channels of several writers (their numbers interleave)
};

Result<RecordingInfo> read_info(const std::string& path);
[[nodiscard]] Losses losses(const RecordingInfo& info);
std::string format_info(const RecordingInfo& info);

}  // namespace cf::recorder
