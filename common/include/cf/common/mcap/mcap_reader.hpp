#pragma once
// Reading MCAP files: the summary through the footer (what a seeking reader uses), and every record in
// order through the data section, chunks decompressed and their CRCs checked. The data-section scan
// takes a file cut short (a recorder killed) up to its last complete record, which is what
// recover() writes out as a whole file again.
#include <functional>
#include <string>
#include <vector>

#include "cf/common/mcap/mcap_records.hpp"

namespace cf::mcap {

struct Summary {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::vector<ChunkIndex> chunk_indexes;
  std::optional<Statistics> statistics;
};

struct ScanResult {
  std::vector<Schema> schemas;
  std::vector<Channel> channels;
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  bool data_end = false;         // the data section ended as it should
  std::uint64_t good_bytes = 0;  // the file up to the end of the last whole record read
  std::string stopped;           // why the scan stopped before the data end ("" if it did not)
};

class Reader {
 public:
  static Result<Reader> open(const std::string& path);
  static Reader from_bytes(std::vector<std::uint8_t> bytes, std::string name = "bytes");

  // The summary section, its CRC checked (error if the file has no footer or no summary).
  [[nodiscard]] Result<Summary> summary() const;
  // Every message in file order with its channel; the data section's CRCs (chunks', the data end's)
  // checked. A record cut short or a bad CRC ends the scan: it says why in `stopped`.
  // The schema is null for a channel without one.
  using OnMessage = std::function<void(const Schema*, const Channel&, const MessageView&)>;
  ScanResult scan(const OnMessage& on_message) const;
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] std::size_t size() const { return bytes_.size(); }

 private:
  Reader(std::vector<std::uint8_t> bytes, std::string name) : bytes_(std::move(bytes)), name_(std::move(name)) {}
  std::vector<std::uint8_t> bytes_;
  std::string name_;
};

// Writes `to` from what `from` holds up to its last complete chunk (a recording killed mid-run), with a
// summary and index: a readable file. Returns what was kept.
Result<ScanResult> recover(const std::string& from, const std::string& to);

}  // namespace cf::mcap
