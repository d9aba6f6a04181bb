#include "cf/recorder/recording_info.hpp"

#include <spdlog/fmt/fmt.h>

#include <map>

#include "cf/common/mcap/mcap_reader.hpp"

namespace cf::recorder {

Result<RecordingInfo> read_info(const std::string& path) {
  auto reader = mcap::Reader::open(path);
  if (!reader) return reader.error();
  RecordingInfo info;
  info.file = path;
  info.bytes = reader->size();
  info.indexed = reader->summary().ok();
  std::map<std::uint16_t, ChannelInfo> by_id;
  bool any = false;
  const auto scan = reader->scan([&](const mcap::Schema* s, const mcap::Channel& c, const mcap::MessageView& m) {
    const double t = static_cast<double>(m.log_time) * 1e-9;
    auto [it, fresh] = by_id.try_emplace(c.id);
    ChannelInfo& ci = it->second;
    if (fresh) {
      ci.topic = c.topic;
      ci.schema = s != nullptr ? s->name : "";
      ci.first = t;
      ci.gap_at = t;
      ci.first_sequence = m.sequence;
    } else if (m.sequence > ci.last_sequence + 1) {
      ci.sequence_skipped += m.sequence - ci.last_sequence - 1;
    } else if (m.sequence <= ci.last_sequence) {
      ++ci.sequence_restarts;
    }
    ci.last_sequence = m.sequence;
    if (!fresh && t - ci.last > ci.longest_gap) {
      ci.longest_gap = t - ci.last;
      ci.gap_at = ci.last;
    }
    ci.last = t;
    ++ci.messages;
    info.start = any ? std::min(info.start, t) : t;
    info.end = any ? std::max(info.end, t) : t;
    any = true;
  });
  info.cut = scan.stopped;
  info.messages = scan.messages;
  info.chunks = scan.chunks;
  for (auto& [id, ci] : by_id) {
    ci.gap_at -= info.start;
    ci.rate = ci.last > ci.first ? static_cast<double>(ci.messages - 1) / (ci.last - ci.first) : 0.0;
    info.channels.push_back(ci);
  }
  return info;
}

Losses losses(const RecordingInfo& info) {
  Losses l;
  for (const auto& c : info.channels) {
    if (c.sequence_restarts > 0) {
      ++l.unaccounted;
      continue;
    }
    ++l.accounted;
    l.samples += c.sequence_skipped;
    if (c.sequence_skipped > 0) ++l.channels;
  }
  return l;
}

std::string format_info(const RecordingInfo& info) {
  std::string out = fmt::format(
      "{}: {} bytes, {} messages in {} chunks over {:.1f} s, {}\n", info.file, info.bytes, info.messages, info.chunks,
      info.end - info.start,
      info.indexed ? "indexed (summary and footer)" : "NOT indexed: " + info.cut + " (cinefleet record --recover)");
  out += fmt::format("{:<48} {:<34} {:>9} {:>9} {:>12} {:>20}  {}\n", "topic", "schema", "messages", "rate Hz",
                     "longest gap", "", "writer's sequence: first, skipped");
  for (const auto& c : info.channels) {
    const std::string sequence =
        c.sequence_restarts > 0 ? "several writers" : fmt::format("{}, {}", c.first_sequence, c.sequence_skipped);
    out += fmt::format("{:<48} {:<34} {:>9} {:>9.1f} {:>7.2f} s at {:>7.1f} s  {}\n", c.topic, c.schema, c.messages,
                       c.rate, c.longest_gap, c.gap_at, sequence);
  }
  const Losses l = losses(info);
  out += fmt::format("dropped: {} samples on the way, on {} of the {} channels of one writer", l.samples, l.channels,
                     l.accounted);
  if (l.unaccounted > 0) out += fmt::format(" ({} channels of several writers not counted)", l.unaccounted);
  return out + "\n";
}

}  // namespace cf::recorder
