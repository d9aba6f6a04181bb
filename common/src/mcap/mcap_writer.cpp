#include "cf/common/mcap/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace cf::mcap {

Result<std::unique_ptr<Writer>> Writer::create(const std::string& path, const WriterOptions& options) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return make_error(path + ": " + std::strerror(errno));
  std::unique_ptr<Writer> w(new Writer(f, options));
  std::vector<std::uint8_t> start(std::begin(kMagic), std::end(kMagic));
  ByteWriter header;
  header.string(options.profile);
  header.string(options.library);
  append_record(start, Opcode::Header, header.bytes());
  if (auto st = w->put(start); !st) return st.error();
  if (std::fflush(f) != 0) return make_error(path + ": " + std::strerror(errno));
  return w;
}

Writer::~Writer() {
  if (!closed_) (void)close();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  for (const auto& s : schemas_) {
    if (s.name == name && s.encoding == encoding && s.data == data) return s.id;
  }
  schemas_.push_back({static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data});
  schema_written_.push_back(false);
  return schemas_.back().id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  for (const auto& c : channels_) {
    if (c.schema_id == schema_id && c.topic == topic && c.message_encoding == message_encoding &&
        c.metadata == metadata)
      return c.id;
  }
  channels_.push_back({static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding, metadata});
  channel_written_.push_back(false);
  return channels_.back().id;
}

void Writer::chunk_record(Opcode op, std::span<const std::uint8_t> content) {
  append_record(chunk_, op, content);
}

Status Writer::write(const MessageView& m) {
  if (closed_) return make_error("mcap: write after close");
  if (m.channel_id == 0 || m.channel_id > channels_.size())
    return make_error("mcap: no channel " + std::to_string(m.channel_id));
  const std::size_t c = m.channel_id - 1U;
  if (!channel_written_[c]) {
    const std::uint16_t s = channels_[c].schema_id;
    if (s != 0 && !schema_written_[s - 1U]) {
      chunk_record(Opcode::Schema, schema_content(schemas_[s - 1U]));
      schema_written_[s - 1U] = true;
    }
    chunk_record(Opcode::Channel, channel_content(channels_[c]));
    channel_written_[c] = true;
  }
  if (chunk_index_.empty() || m.log_time < chunk_start_) chunk_start_ = m.log_time;
  if (chunk_index_.empty() || m.log_time > chunk_end_) chunk_end_ = m.log_time;
  chunk_index_[m.channel_id].emplace_back(m.log_time, chunk_.size());
  chunk_record(Opcode::Message, message_content(m));
  if (stats_.message_count == 0 || m.log_time < stats_.message_start_time) stats_.message_start_time = m.log_time;
  stats_.message_end_time = std::max(stats_.message_end_time, m.log_time);
  ++stats_.message_count;
  ++stats_.channel_message_counts[m.channel_id];
  if (chunk_.size() >= options_.chunk_size) return flush();
  return {};
}

Status Writer::put(std::span<const std::uint8_t> bytes) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    return make_error(std::string("mcap: write failed: ") + std::strerror(errno));
  data_crc_ = crc32(bytes, data_crc_);
  offset_ += bytes.size();
  return {};
}

Status Writer::flush() {
  if (closed_ || chunk_.empty()) return {};
  const bool zstd = options_.compression == Compression::Zstd;
  std::vector<std::uint8_t> compressed;
  if (zstd) compressed = zstd_compress(chunk_, options_.zstd_level);
  const std::span<const std::uint8_t> records = zstd ? std::span<const std::uint8_t>(compressed) : chunk_;
  ByteWriter content;
  content.u64(chunk_index_.empty() ? 0 : chunk_start_);
  content.u64(chunk_index_.empty() ? 0 : chunk_end_);
  content.u64(chunk_.size());
  content.u32(crc32(chunk_));
  content.string(zstd ? "zstd" : "");
  content.u64(records.size());
  content.raw(records);
  std::vector<std::uint8_t> out;
  append_record(out, Opcode::Chunk, content.bytes());
  ChunkIndex index;
  index.message_start_time = chunk_index_.empty() ? 0 : chunk_start_;
  index.message_end_time = chunk_index_.empty() ? 0 : chunk_end_;
  index.chunk_start_offset = offset_;
  index.chunk_length = out.size();
  index.compression = zstd ? "zstd" : "";
  index.compressed_size = records.size();
  index.uncompressed_size = chunk_.size();
  for (const auto& [channel, entries] : chunk_index_) {
    index.message_index_offsets[channel] = offset_ + out.size();
    ByteWriter mi;
    mi.u16(channel);
    mi.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) {
      mi.u64(time);
      mi.u64(at);
    }
    append_record(out, Opcode::MessageIndex, mi.bytes());
  }
  index.message_index_length = out.size() - index.chunk_length;
  if (auto st = put(out); !st) return st;
  // On disk now: a process killed from here on loses nothing of this chunk.
  if (std::fflush(file_) != 0) return make_error(std::string("mcap: flush failed: ") + std::strerror(errno));
  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
  return {};
}

Status Writer::close() {
  if (closed_) return {};
  Status st = flush();
  closed_ = true;
  if (!st) {
    std::fclose(file_);
    return st;
  }
  std::vector<std::uint8_t> tail;
  ByteWriter data_end;
  data_end.u32(data_crc_);
  append_record(tail, Opcode::DataEnd, data_end.bytes());
  const std::uint64_t summary_start = offset_ + tail.size();
  // The summary, grouped by opcode, each group's place noted for the summary offsets.
  struct Group {
    Opcode op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, const auto& items, auto content_of) {
    if (items.empty()) return;
    const std::uint64_t start = offset_ + tail.size();
    for (const auto& item : items) append_record(tail, op, content_of(item));
    groups.push_back({op, start, offset_ + tail.size() - start});
  };
  group(Opcode::Schema, schemas_, schema_content);
  group(Opcode::Channel, channels_, channel_content);
  group(Opcode::ChunkIndex, chunk_indexes_, chunk_index_content);
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  group(Opcode::Statistics, std::vector<Statistics>{stats_}, statistics_content);
  const std::uint64_t summary_offset_start = offset_ + tail.size();
  for (const auto& g : groups) {
    ByteWriter so;
    so.u8(static_cast<std::uint8_t>(g.op));
    so.u64(g.start);
    so.u64(g.length);
    append_record(tail, Opcode::SummaryOffset, so.bytes());
  }
  // The footer's CRC covers the summary up to its own summary_offset_start field.
  ByteWriter footer;
  footer.u64(summary_start);
  footer.u64(summary_offset_start);
  std::vector<std::uint8_t> covered(tail.begin() + static_cast<std::ptrdiff_t>(summary_start - offset_), tail.end());
  covered.push_back(static_cast<std::uint8_t>(Opcode::Footer));
  for (int i = 0; i < 8; ++i) covered.push_back(static_cast<std::uint8_t>(std::uint64_t{20} >> (8 * i)));
  covered.insert(covered.end(), footer.bytes().begin(), footer.bytes().end());
  footer.u32(crc32(covered));
  append_record(tail, Opcode::Footer, footer.bytes());
  tail.insert(tail.end(), std::begin(kMagic), std::end(kMagic));
  st = put(tail);
  if (std::fclose(file_) != 0 && st) st = make_error(std::string("mcap: close failed: ") + std::strerror(errno));
  return st;
}

}  // namespace cf::mcap
