#include "cf/common/mcap/mcap_records.hpp"

#include <zlib.h>
#include <zstd.h>

namespace cf::mcap {

void ByteWriter::string(std::string_view s) {
  u32(static_cast<std::uint32_t>(s.size()));
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void ByteWriter::string_map(const std::map<std::string, std::string>& m) {
  ByteWriter entries;
  for (const auto& [k, v] : m) {
    entries.string(k);
    entries.string(v);
  }
  u32(static_cast<std::uint32_t>(entries.size()));
  raw(entries.bytes());
}

void ByteWriter::u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& m) {
  u32(static_cast<std::uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    u16(k);
    u64(v);
  }
}

std::optional<std::span<const std::uint8_t>> ByteReader::bytes(std::uint64_t n) {
  if (remaining() < n) {
    at_ = b_.size();
    return std::nullopt;
  }
  const auto out = b_.subspan(at_, static_cast<std::size_t>(n));
  at_ += static_cast<std::size_t>(n);
  return out;
}

std::optional<std::string> ByteReader::string() {
  const auto n = u32();
  if (!n) return std::nullopt;
  const auto b = bytes(*n);
  if (!b) return std::nullopt;
  return std::string(b->begin(), b->end());
}

std::optional<std::map<std::string, std::string>> ByteReader::string_map() {
  const auto n = u32();
  if (!n) return std::nullopt;
  const auto b = bytes(*n);
  if (!b) return std::nullopt;
  ByteReader entries(*b);
  std::map<std::string, std::string> out;
  while (entries.remaining() > 0) {
    auto k = entries.string();
    auto v = entries.string();
    if (!k || !v) return std::nullopt;
    out[*k] = *v;
  }
  return out;
}

std::optional<std::map<std::uint16_t, std::uint64_t>> ByteReader::u16_u64_map() {
  const auto n = u32();
  if (!n) return std::nullopt;
  const auto b = bytes(*n);
  if (!b || *n % 10 != 0) return std::nullopt;
  ByteReader entries(*b);
  std::map<std::uint16_t, std::uint64_t> out;
  while (entries.remaining() > 0) {
    const auto k = entries.u16();
    const auto v = entries.u64();
    out[*k] = *v;
  }
  return out;
}

std::vector<std::uint8_t> schema_content(const Schema& s) {
  ByteWriter w;
  w.u16(s.id);
  w.string(s.name);
  w.string(s.encoding);
  w.string(s.data);  // uint32 length-prefixed bytes: the same layout as a string
  return std::move(w.bytes());
}

std::vector<std::uint8_t> channel_content(const Channel& c) {
  ByteWriter w;
  w.u16(c.id);
  w.u16(c.schema_id);
  w.string(c.topic);
  w.string(c.message_encoding);
  w.string_map(c.metadata);
  return std::move(w.bytes());
}

std::vector<std::uint8_t> message_content(const MessageView& m) {
  ByteWriter w;
  w.u16(m.channel_id);
  w.u32(m.sequence);
  w.u64(m.log_time);
  w.u64(m.publish_time);
  w.raw(m.data);
  return std::move(w.bytes());
}

std::vector<std::uint8_t> chunk_index_content(const ChunkIndex& c) {
  ByteWriter w;
  w.u64(c.message_start_time);
  w.u64(c.message_end_time);
  w.u64(c.chunk_start_offset);
  w.u64(c.chunk_length);
  w.u16_u64_map(c.message_index_offsets);
  w.u64(c.message_index_length);
  w.string(c.compression);
  w.u64(c.compressed_size);
  w.u64(c.uncompressed_size);
  return std::move(w.bytes());
}

std::vector<std::uint8_t> statistics_content(const Statistics& s) {
  ByteWriter w;
  w.u64(s.message_count);
  w.u16(s.schema_count);
  w.u32(s.channel_count);
  w.u32(s.attachment_count);
  w.u32(s.metadata_count);
  w.u32(s.chunk_count);
  w.u64(s.message_start_time);
  w.u64(s.message_end_time);
  w.u16_u64_map(s.channel_message_counts);
  return std::move(w.bytes());
}

namespace {
Error truncated(const char* record) {
  return make_error(std::string(record) + " record: truncated or malformed");
}
}  // namespace

Result<Schema> parse_schema(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  Schema s;
  const auto id = r.u16();
  auto name = r.string();
  auto encoding = r.string();
  auto data = r.string();
  if (!id || !name || !encoding || !data) return truncated("schema");
  s.id = *id;
  s.name = std::move(*name);
  s.encoding = std::move(*encoding);
  s.data = std::move(*data);
  return s;
}

Result<Channel> parse_channel(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  Channel c;
  const auto id = r.u16();
  const auto schema = r.u16();
  auto topic = r.string();
  auto encoding = r.string();
  auto metadata = r.string_map();
  if (!id || !schema || !topic || !encoding || !metadata) return truncated("channel");
  c.id = *id;
  c.schema_id = *schema;
  c.topic = std::move(*topic);
  c.message_encoding = std::move(*encoding);
  c.metadata = std::move(*metadata);
  return c;
}

Result<MessageView> parse_message(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  const auto channel = r.u16();
  const auto sequence = r.u32();
  const auto log_time = r.u64();
  const auto publish_time = r.u64();
  if (!channel || !sequence || !log_time || !publish_time) return truncated("message");
  return MessageView{*channel, *sequence, *log_time, *publish_time, content.subspan(r.position())};
}

Result<ChunkIndex> parse_chunk_index(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  ChunkIndex c;
  const auto start = r.u64(), end = r.u64(), offset = r.u64(), length = r.u64();
  auto offsets = r.u16_u64_map();
  const auto index_length = r.u64();
  auto compression = r.string();
  const auto compressed = r.u64(), uncompressed = r.u64();
  if (!start || !end || !offset || !length || !offsets || !index_length || !compression || !compressed || !uncompressed)
    return truncated("chunk index");
  c = {*start,      *end,         *offset, *length, std::move(*offsets), *index_length, std::move(*compression),
       *compressed, *uncompressed};
  return c;
}

Result<Statistics> parse_statistics(std::span<const std::uint8_t> content) {
  ByteReader r(content);
  Statistics s;
  const auto messages = r.u64();
  const auto schemas = r.u16();
  const auto channels = r.u32(), attachments = r.u32(), metadata = r.u32(), chunks = r.u32();
  const auto start = r.u64(), end = r.u64();
  auto counts = r.u16_u64_map();
  if (!messages || !schemas || !channels || !attachments || !metadata || !chunks || !start || !end || !counts)
    return truncated("statistics");
  s = {*messages, *schemas, *channels, *attachments, *metadata, *chunks, *start, *end, std::move(*counts)};
  return s;
}

void append_record(std::vector<std::uint8_t>& out, Opcode op, std::span<const std::uint8_t> content) {
  out.push_back(static_cast<std::uint8_t>(op));
  const std::uint64_t n = content.size();
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(n >> (8 * i)));
  out.insert(out.end(), content.begin(), content.end());
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  // zlib takes at most 4 GiB a call (uInt); chunks and whole recordings can be larger.
  std::size_t at = 0;
  while (at < bytes.size()) {
    const std::size_t n = std::min<std::size_t>(bytes.size() - at, 1U << 30U);
    crc = static_cast<std::uint32_t>(::crc32(crc, bytes.data() + at, static_cast<uInt>(n)));
    at += n;
  }
  return crc;
}

std::vector<std::uint8_t> zstd_compress(std::span<const std::uint8_t> bytes, int level) {
  std::vector<std::uint8_t> out(ZSTD_compressBound(bytes.size()));
  const std::size_t n = ZSTD_compress(out.data(), out.size(), bytes.data(), bytes.size(), level);
  out.resize(ZSTD_isError(n) ? 0 : n);
  return out;
}

Result<std::vector<std::uint8_t>> zstd_decompress(std::span<const std::uint8_t> bytes, std::uint64_t size) {
  if (size > (std::uint64_t{1} << 34U))
    return make_error("chunk: uncompressed size " + std::to_string(size) + " is absurd");
  std::vector<std::uint8_t> out(static_cast<std::size_t>(size));
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), bytes.data(), bytes.size());
  if (ZSTD_isError(n)) return make_error(std::string("chunk: zstd: ") + ZSTD_getErrorName(n));
  if (n != size)
    return make_error("chunk: zstd gave " + std::to_string(n) + " bytes, the chunk says " + std::to_string(size));
  return out;
}

}  // namespace cf::mcap
