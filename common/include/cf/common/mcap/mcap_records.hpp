#pragma once
// MCAP (https://mcap.dev/spec, major version 0): the records cinefleet writes and reads, and the
// little-endian wire helpers they are built with. No DDS: a recording is bytes and timestamps.
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cf/common/result.hpp"

namespace cf::mcap {

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class Opcode : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Statistics = 0x0B,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

struct Schema {
  std::uint16_t id = 0;
  std::string name;
  std::string encoding;  // "omgidl", "jsonschema"
  std::string data;
  bool operator==(const Schema&) const = default;
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // "cdr", "json"
  std::map<std::string, std::string> metadata;
  bool operator==(const Channel&) const = default;
};

// A message as written (its data borrowed) and as read (its data a view into the reader's bytes).
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0;      // ns
  std::uint64_t publish_time = 0;  // ns
  std::span<const std::uint8_t> data;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::uint64_t chunk_start_offset = 0, chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0, uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

// Little-endian appends: a record's content is built in one of these.
class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void string(std::string_view s);  // uint32 length + bytes
  void raw(std::span<const std::uint8_t> b) { bytes_.insert(bytes_.end(), b.begin(), b.end()); }
  void string_map(const std::map<std::string, std::string>& m);
  void u16_u64_map(const std::map<std::uint16_t, std::uint64_t>& m);
  [[nodiscard]] std::vector<std::uint8_t>& bytes() { return bytes_; }
  [[nodiscard]] std::size_t size() const { return bytes_.size(); }

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> bytes_;
};

// Bounds-checked little-endian reads; every read past the end fails (and leaves the reader failed).
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> b) : b_(b) {}
  std::optional<std::uint8_t> u8() { return take_le<std::uint8_t>(1); }
  std::optional<std::uint16_t> u16() { return take_le<std::uint16_t>(2); }
  std::optional<std::uint32_t> u32() { return take_le<std::uint32_t>(4); }
  std::optional<std::uint64_t> u64() { return take_le<std::uint64_t>(8); }
  std::optional<std::string> string();
  std::optional<std::span<const std::uint8_t>> bytes(std::uint64_t n);
  std::optional<std::map<std::string, std::string>> string_map();
  std::optional<std::map<std::uint16_t, std::uint64_t>> u16_u64_map();
  [[nodiscard]] std::size_t position() const { return at_; }
  [[nodiscard]] std::size_t remaining() const { return b_.size() - at_; }

 private:
  template <typename T>
  std::optional<T> take_le(std::size_t n) {
    if (remaining() < n) {
      at_ = b_.size();
      return std::nullopt;
    }
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b_[at_ + i]) << (8 * i);
    at_ += n;
    return static_cast<T>(v);
  }
  std::span<const std::uint8_t> b_;
  std::size_t at_ = 0;
};

// A record's content, serialized (without its opcode and length).
std::vector<std::uint8_t> schema_content(const Schema& s);
std::vector<std::uint8_t> channel_content(const Channel& c);
std::vector<std::uint8_t> message_content(const MessageView& m);
std::vector<std::uint8_t> chunk_index_content(const ChunkIndex& c);
std::vector<std::uint8_t> statistics_content(const Statistics& s);
Result<Schema> parse_schema(std::span<const std::uint8_t> content);
Result<Channel> parse_channel(std::span<const std::uint8_t> content);
Result<MessageView> parse_message(std::span<const std::uint8_t> content);
Result<ChunkIndex> parse_chunk_index(std::span<const std::uint8_t> content);
Result<Statistics> parse_statistics(std::span<const std::uint8_t> content);

// <opcode><uint64 length><content> appended to `out`.
void append_record(std::vector<std::uint8_t>& out, Opcode op, std::span<const std::uint8_t> content);

// CRC-32 (IEEE 802.3, zlib's), continuing from `crc` (0 to start).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

// zstd, as the "zstd" compression of a chunk's records.
std::vector<std::uint8_t> zstd_compress(std::span<const std::uint8_t> bytes, int level);
Result<std::vector<std::uint8_t>> zstd_decompress(std::span<const std::uint8_t> bytes, std::uint64_t size);

}  // namespace cf::mcap
