#pragma once
// An MCAP writer for recordings that must survive their process being killed: messages go into chunks
// (zstd or none), each chunk with its message indexes written and flushed to the file as it closes, so
// a SIGKILL loses at most the chunk being filled; close() adds the data end, the summary (schemas,
// channels, chunk indexes, statistics), its offsets and the footer, so readers can seek.
// A schema or channel is written into the chunk where it is first used.
#include <cstdio>
#include <memory>
#include <string>

#include "cf/common/mcap/mcap_records.hpp"

namespace cf::mcap {

enum class Compression { None, Zstd };

struct WriterOptions {
  std::string profile;  // "" (no well-known profile fits DDS CDR with OMG IDL schemas)
  std::string library = "cinefleet";
  Compression compression = Compression::Zstd;
  int zstd_level = 3;
  std::size_t chunk_size = 1U << 20U;  // uncompressed bytes: a chunk closes when it holds this much
};

class Writer {
 public:
  // Creates (truncates) the file and writes the magic and the header.
  static Result<std::unique_ptr<Writer>> create(const std::string& path, const WriterOptions& options = {});
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Ids from 1, in order; the same schema or channel given twice gets its first id.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  Status write(const MessageView& message);
  // Closes the chunk being filled (a recorder calls this on a timer too: what is on disk is then at most
  // that old).
  Status flush();
  Status close();

  [[nodiscard]] const Statistics& statistics() const { return stats_; }
  [[nodiscard]] std::uint64_t bytes_written() const { return offset_; }

 private:
  Writer(std::FILE* file, const WriterOptions& options) : file_(file), options_(options) {}
  Status put(std::span<const std::uint8_t> bytes);
  void chunk_record(Opcode op, std::span<const std::uint8_t> content);

  std::FILE* file_;
  WriterOptions options_;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  bool closed_ = false;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<bool> schema_written_, channel_written_;  // by id - 1
  // The chunk being filled.
  std::vector<std::uint8_t> chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;  // (time, offset)
  std::vector<ChunkIndex> chunk_indexes_;
  Statistics stats_;
};

}  // namespace cf::mcap
