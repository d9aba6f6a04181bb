// MCAP recordings: bytes worked by hand from the specification (https://mcap.dev/spec), a round trip
// through chunks and the summary, and what a recorder killed mid-run leaves (and recover() makes of it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cf/common/mcap/mcap_reader.hpp"
#include "cf/common/mcap/mcap_writer.hpp"

namespace cf::mcap {
namespace {

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& b) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

struct TempFile {
  std::string path;
  explicit TempFile(const std::string& name)
      : path((std::filesystem::temp_directory_path() / ("cf-mcap-" + std::to_string(::getpid()) + "-" + name))
                 .string()) {}
  ~TempFile() { std::filesystem::remove(path); }
};

WriterOptions options(Compression compression, std::size_t chunk_size = 1U << 20U) {
  WriterOptions o;
  o.compression = compression;
  o.chunk_size = chunk_size;
  return o;
}

std::vector<std::uint8_t> le64(std::uint64_t v) {
  std::vector<std::uint8_t> b;
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  return b;
}

// 300 messages on three channels, 1 ms apart; message k's data is k's 4 bytes, then k % 7 more.
void write_three_channels(Writer& w, int messages = 300) {
  const auto idl = w.add_schema("cinefleet::msg::Event", "omgidl", "module cinefleet { struct Event { long x; }; };");
  const auto json = w.add_schema("foxglove.LocationFix", "jsonschema", R"({"type":"object"})");
  const std::array<std::uint16_t, 3> channels{
      w.add_channel(idl, "cinefleet/event", "cdr"),
      w.add_channel(idl, "onboard/vehicle_state", "cdr", {{"partition", "drone1"}}),
      w.add_channel(json, "/drones/drone1/fix", "json")};
  for (int k = 0; k < messages; ++k) {
    std::vector<std::uint8_t> data{static_cast<std::uint8_t>(k), static_cast<std::uint8_t>(k >> 8), 0, 0};
    data.resize(4 + static_cast<std::size_t>(k % 7), 0x5A);
    const std::uint64_t t = 1'000'000'000ULL + static_cast<std::uint64_t>(k) * 1'000'000ULL;
    ASSERT_TRUE(w.write({channels[static_cast<std::size_t>(k % 3)], static_cast<std::uint32_t>(k), t, t - 500, data}));
  }
}

TEST(Mcap, Crc32IsZlibsIeeeCrc) {
  const std::string check = "123456789";
  EXPECT_EQ(crc32({reinterpret_cast<const std::uint8_t*>(check.data()), check.size()}), 0xCBF43926U);
}

TEST(Mcap, TheFileStartsWithTheMagicAndTheHeaderAsTheSpecLaysThemOut) {
  // Arrange
  TempFile f("header.mcap");
  // Act
  {
    auto w = Writer::create(f.path, options(Compression::None));
    ASSERT_TRUE(w) << w.error().message;
  }
  const auto b = file_bytes(f.path);
  // Assert: 0x89 "MCAP0\r\n", then op 0x01, length 17 (profile "": 4 bytes; "cinefleet": 4 + 9).
  std::vector<std::uint8_t> expected{0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n', 0x01};
  const auto length = le64(17);
  expected.insert(expected.end(), length.begin(), length.end());
  for (const int x : {0, 0, 0, 0, 9, 0, 0, 0}) expected.push_back(static_cast<std::uint8_t>(x));
  for (const char c : std::string("cinefleet")) expected.push_back(static_cast<std::uint8_t>(c));
  ASSERT_GE(b.size(), expected.size());
  EXPECT_EQ(std::vector<std::uint8_t>(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(expected.size())), expected);
  // ... and it ends with a footer of 20 bytes and the magic again.
  EXPECT_TRUE(std::equal(std::begin(kMagic), std::end(kMagic), b.end() - 8));
  EXPECT_EQ(b[b.size() - 8 - 29], 0x02);
}

TEST(Mcap, AMessageRecordIsItsFieldsLittleEndianThenItsData) {
  // Arrange: channel 1, sequence 7, log time 1000 ns, publish time 999 ns, data AA BB.
  const std::vector<std::uint8_t> data{0xAA, 0xBB};
  std::vector<std::uint8_t> out;
  // Act
  append_record(out, Opcode::Message, message_content({1, 7, 1000, 999, data}));
  // Assert: 0x05, length 24 = 2 + 4 + 8 + 8 + 2.
  const std::vector<std::uint8_t> expected{0x05, 24, 0, 0, 0, 0, 0,    0,    0, 1, 0, 7, 0, 0, 0,    0xE8, 0x03,
                                           0,    0,  0, 0, 0, 0, 0xE7, 0x03, 0, 0, 0, 0, 0, 0, 0xAA, 0xBB};
  EXPECT_EQ(out, expected);
}

TEST(Mcap, WhatIsWrittenIsReadBackThroughChunksAndTheSummary) {
  // Arrange: zstd chunks of about 2 kB.
  TempFile f("round.mcap");
  {
    auto w = Writer::create(f.path, options(Compression::Zstd, 2048));
    ASSERT_TRUE(w);
    write_three_channels(**w);
    ASSERT_TRUE((*w)->close());
  }
  // Act
  auto r = Reader::open(f.path);
  ASSERT_TRUE(r) << r.error().message;
  const auto summary = r->summary();
  std::vector<std::pair<std::string, std::uint32_t>> seen;
  bool data_ok = true;
  const ScanResult scan = r->scan([&](const Schema* s, const Channel& c, const MessageView& m) {
    seen.emplace_back(c.topic, m.sequence);
    const auto k = m.sequence;
    data_ok = data_ok && m.data.size() == 4 + k % 7 && m.data[0] == static_cast<std::uint8_t>(k) &&
              m.log_time == 1'000'000'000ULL + k * 1'000'000ULL && m.publish_time == m.log_time - 500 && s != nullptr &&
              (c.message_encoding == "json") == (s->encoding == "jsonschema");
  });
  // Assert: every message, in order, on its channel, its bytes as written.
  ASSERT_TRUE(summary) << summary.error().message;
  EXPECT_TRUE(scan.data_end) << scan.stopped;
  EXPECT_EQ(scan.stopped, "");
  ASSERT_EQ(seen.size(), 300u);
  const std::array<std::string, 3> topics{"cinefleet/event", "onboard/vehicle_state", "/drones/drone1/fix"};
  for (std::uint32_t k = 0; k < 300; ++k) {
    EXPECT_EQ(seen[k].second, k);
    EXPECT_EQ(seen[k].first, topics[k % 3]);
  }
  EXPECT_TRUE(data_ok);
  // The summary: the two schemas, the three channels (with metadata), a chunk index per chunk, the counts.
  ASSERT_EQ(summary->schemas.size(), 2u);
  EXPECT_EQ(summary->schemas[1].name, "foxglove.LocationFix");
  ASSERT_EQ(summary->channels.size(), 3u);
  EXPECT_EQ(summary->channels[1].metadata.at("partition"), "drone1");
  ASSERT_TRUE(summary->statistics);
  const Statistics& st = *summary->statistics;
  EXPECT_EQ(st.message_count, 300u);
  EXPECT_EQ(st.channel_message_counts.at(1), 100u);
  EXPECT_EQ(st.message_start_time, 1'000'000'000ULL);
  EXPECT_EQ(st.message_end_time, 1'000'000'000ULL + 299ULL * 1'000'000ULL);
  EXPECT_GT(st.chunk_count, 2u);
  EXPECT_EQ(summary->chunk_indexes.size(), st.chunk_count);
  EXPECT_EQ(scan.chunks, st.chunk_count);
  // Each chunk index points at a chunk record (op 0x06) whose length it gives.
  const auto b = file_bytes(f.path);
  for (const auto& ci : summary->chunk_indexes) {
    EXPECT_EQ(b[ci.chunk_start_offset], 0x06);
    EXPECT_EQ(ci.compression, "zstd");
    for (const auto& [channel, at] : ci.message_index_offsets) EXPECT_EQ(b[at], 0x07) << channel;
  }
}

TEST(Mcap, ACorruptChunkOrSummaryIsRefusedWithWhy) {
  // Arrange
  TempFile f("corrupt.mcap"), g("corrupt2.mcap");
  {
    auto w = Writer::create(f.path, options(Compression::None, 1024));
    ASSERT_TRUE(w);
    write_three_channels(**w, 60);
    ASSERT_TRUE((*w)->close());
  }
  auto b = file_bytes(f.path);
  const auto summary = Reader::open(f.path)->summary();
  ASSERT_TRUE(summary);
  const auto& first = summary->chunk_indexes[0];
  // Act: one byte of the first chunk's last record (a message's data), then one byte of the summary.
  auto chunk_hit = b;
  chunk_hit[first.chunk_start_offset + first.chunk_length - 1] ^= 0xFF;
  auto summary_hit = b;
  summary_hit[summary_hit.size() - 8 - 29 - 3] ^= 0xFF;
  write_bytes(g.path, chunk_hit);
  const auto scan = Reader::open(g.path)->scan({});
  write_bytes(g.path, summary_hit);
  const auto bad_summary = Reader::open(g.path)->summary();
  // Assert
  EXPECT_FALSE(scan.data_end);
  EXPECT_NE(scan.stopped.find("uncompressed CRC mismatch"), std::string::npos) << scan.stopped;
  EXPECT_EQ(scan.messages, 0u);
  ASSERT_FALSE(bad_summary);
  EXPECT_NE(bad_summary.error().message.find("summary CRC mismatch"), std::string::npos) << bad_summary.error().message;
}

TEST(Mcap, AWriterKilledMidRunLeavesItsFlushedChunksWhichRecoverMakesAWholeFile) {
  // Arrange: 300 messages, flushed after 200 (a recorder's timer), 100 more in the chunk being filled,
  // then the process "killed": the file as it is on disk, and a second one cut inside a chunk.
  TempFile f("killed.mcap"), cut("cut.mcap"), recovered("recovered.mcap");
  std::vector<std::uint8_t> on_disk;
  {
    auto w = Writer::create(f.path, options(Compression::Zstd));
    ASSERT_TRUE(w);
    write_three_channels(**w, 200);
    ASSERT_TRUE((*w)->flush());
    const auto b = file_bytes(f.path);  // what a SIGKILL now would leave
    on_disk = b;
    write_three_channels(**w, 100);  // not flushed
    ASSERT_TRUE((*w)->close());
  }
  write_bytes(f.path, on_disk);
  auto cut_short = on_disk;
  const std::size_t chunk_at = 8 + 9 + 17;  // past the magic and the header
  ASSERT_EQ(on_disk[chunk_at], 0x06);
  std::uint64_t chunk_length = 0;
  for (int i = 0; i < 8; ++i)
    chunk_length |= std::uint64_t{on_disk[chunk_at + 1 + static_cast<std::size_t>(i)]} << (8 * i);
  cut_short.resize(chunk_at + 9 + chunk_length / 2);  // inside the only chunk's records
  write_bytes(cut.path, cut_short);
  // Act
  const auto killed = Reader::open(f.path);
  ASSERT_TRUE(killed);
  const auto scan = killed->scan({});
  const auto result = recover(f.path, recovered.path);
  const auto cut_scan = Reader::open(cut.path)->scan({});
  // Assert: no footer; the scan reads the flushed chunk's 200 messages; recover() writes them as a
  // whole file with its summary.
  EXPECT_FALSE(killed->summary());
  EXPECT_EQ(scan.messages, 200u);
  EXPECT_FALSE(scan.data_end);
  EXPECT_EQ(scan.stopped, "the file ends without a data end record");
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(result->messages, 200u);
  auto r = Reader::open(recovered.path);
  ASSERT_TRUE(r);
  const auto summary = r->summary();
  ASSERT_TRUE(summary) << summary.error().message;
  EXPECT_EQ(summary->statistics->message_count, 200u);
  EXPECT_EQ(summary->channels.size(), 3u);
  EXPECT_TRUE(r->scan({}).data_end);
  EXPECT_EQ(cut_scan.messages, 0u);  // the only chunk is incomplete: nothing of it
  EXPECT_NE(cut_scan.stopped.find("cut short"), std::string::npos) << cut_scan.stopped;
}

TEST(Mcap, AMessageOnAChannelNeverAddedIsRefused) {
  TempFile f("nochannel.mcap");
  auto w = Writer::create(f.path);
  ASSERT_TRUE(w);
  const std::vector<std::uint8_t> data{1};
  const auto st = (*w)->write({4, 0, 1, 1, data});
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().message, "mcap: no channel 4");
}

}  // namespace
}  // namespace cf::mcap
