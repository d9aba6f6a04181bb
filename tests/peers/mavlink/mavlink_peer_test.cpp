// Issue 18, "an independent peer": npm's node-mavlink, installed at test time into the build folder
// (never linked), reads every frame cinefleet's codec writes and writes frames cinefleet's codec reads,
// for every message of the table, every field compared. Skipped, saying why, where npm or node cannot
// be had; never passing without the peer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/message_table.hpp"
#include "cf/common/mavlink/payload.hpp"
#include "cf/test/npm_peer.hpp"
#include "cf/test/support.hpp"

namespace cf::mavlink {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Field i of a message gets i + 1 (floats i + 1.5; text "field<i>"; array element k: i + 1 + k): the
// rule peer.mjs follows too.
json value_of(const Field& f, std::size_t i) {
  const bool real = f.type == FieldType::F32 || f.type == FieldType::F64;
  auto one = [&](std::size_t k) { return real ? static_cast<double>(i + k) + 1.5 : static_cast<double>(i + k + 1); };
  if (f.type == FieldType::Char) return "field" + std::to_string(i);
  if (f.count == 1) return one(0);
  json a = json::array();
  for (std::size_t k = 0; k < f.count; ++k) a.push_back(one(k));
  return a;
}

class MavlinkPeer : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path npm_dir = CF_NPM_PEERS_DIR;
    // mavlink-mappings pinned too: node-mavlink takes its message definitions from there.
    const auto why =
        test::install_npm_packages(npm_dir.string(), {"node-mavlink@2.3.0", "mavlink-mappings@1.0.21-20250824-1"});
    if (!why.empty()) GTEST_SKIP() << why;
    // The script next to its node_modules, so that node resolves the package from there.
    script_ = (npm_dir / "peer.mjs").string();
    fs::copy_file(test::source("tests/peers/mavlink/peer.mjs"), script_, fs::copy_options::overwrite_existing);
  }
  test::ProcessResult node(const std::vector<std::string>& args) {
    std::vector<std::string> argv{"/usr/bin/env", "node", script_};
    argv.insert(argv.end(), args.begin(), args.end());
    return test::run_process(argv, std::chrono::seconds(60));
  }
  static std::vector<json> lines(const std::string& output) {
    std::vector<json> out;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] == '{') out.push_back(json::parse(line));
    }
    return out;
  }
  test::TempDir dir_;
  std::string script_;
};

void expect_field(const std::string& where, const json& want, const json& got) {
  if (want.is_string()) {
    EXPECT_EQ(got, want) << where;
  } else if (want.is_array()) {
    ASSERT_TRUE(got.is_array()) << where << ": " << got;
    ASSERT_EQ(got.size(), want.size()) << where;
    for (std::size_t k = 0; k < want.size(); ++k)
      EXPECT_NEAR(got[k].get<double>(), want[k].get<double>(), 1e-6) << where;
  } else {
    EXPECT_NEAR(got.get<double>(), want.get<double>(), 1e-6) << where;
  }
}

TEST_F(MavlinkPeer, ReadsEveryFrameWeWriteWithEveryField) {
  // Arrange: one frame per message, every field set by the rule, in one file.
  std::vector<std::uint8_t> stream;
  std::uint8_t seq = 0;
  for (const auto& m : messages()) {
    PayloadWriter w(m);
    for (std::size_t i = 0; i < m.fields.size(); ++i) {
      const Field& f = m.fields[i];
      const json v = value_of(f, i);
      if (v.is_string()) {
        ASSERT_TRUE(w.set_text(f.name, v.get<std::string>()));
      } else if (v.is_array()) {
        for (std::size_t k = 0; k < v.size(); ++k) ASSERT_TRUE(w.set(f.name, v[k].get<double>(), k));
      } else {
        ASSERT_TRUE(w.set(f.name, v.get<double>())) << m.name << "." << f.name;
      }
    }
    Frame frame;
    frame.sequence = seq++, frame.system_id = 1, frame.component_id = 191, frame.message_id = m.id;
    frame.payload = w.bytes();
    const auto bytes = encode(frame);
    ASSERT_TRUE(bytes) << bytes.error().message;
    stream.insert(stream.end(), bytes->begin(), bytes->end());
  }
  std::ofstream(dir_.file("ours.bin"), std::ios::binary)
      .write(reinterpret_cast<const char*>(stream.data()), static_cast<std::streamsize>(stream.size()));
  // Act
  const auto r = node({"decode", dir_.file("ours.bin")});
  // Assert: every frame decoded there, its CRC valid, every field the value we wrote.
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto got = lines(r.output);
  ASSERT_EQ(got.size(), messages().size() + 1) << r.output;
  EXPECT_EQ(got.back()["crc_errors"], 0);
  for (std::size_t n = 0; n < messages().size(); ++n) {
    const MessageInfo& m = messages()[n];
    EXPECT_EQ(got[n]["name"], std::string(m.name));
    EXPECT_EQ(got[n]["compid"], 191);
    for (std::size_t i = 0; i < m.fields.size(); ++i) {
      const std::string where = std::string(m.name) + "." + std::string(m.fields[i].name);
      ASSERT_TRUE(got[n]["fields"].contains(std::string(m.fields[i].name))) << where;
      expect_field(where, value_of(m.fields[i], i), got[n]["fields"][std::string(m.fields[i].name)]);
    }
  }
}

TEST_F(MavlinkPeer, FramesItWritesAreReadHereWithEveryField) {
  // Arrange
  std::vector<std::string> args{"encode", dir_.file("theirs.bin")};
  for (const auto& m : messages()) args.push_back(std::to_string(m.id));
  // Act
  const auto r = node(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string bytes = test::read_file(dir_.file("theirs.bin"));
  FrameParser parser;
  const auto frames = parser.push(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  // Assert
  const auto set = lines(r.output);
  ASSERT_EQ(frames.size(), messages().size());
  ASSERT_EQ(set.size(), messages().size());
  EXPECT_EQ(parser.counters().bad_crc, 0u);
  EXPECT_EQ(parser.counters().dropped_bytes, 0u);
  for (std::size_t n = 0; n < frames.size(); ++n) {
    const MessageInfo& m = *find_message(frames[n].message_id);
    EXPECT_EQ(set[n]["msgid"], m.id);
    const PayloadReader reader(m, frames[n].payload);
    for (const auto& [name, want] : set[n]["fields"].items()) {
      const std::string where = std::string(m.name) + "." + name;
      const auto slot = find_field(m, name);
      ASSERT_TRUE(slot) << where << ": a field the peer has and the table has not";
      if (want.is_string()) {
        EXPECT_EQ(*reader.text(name), want.get<std::string>()) << where;
      } else if (want.is_array()) {
        for (std::size_t k = 0; k < want.size(); ++k)
          EXPECT_NEAR(*reader.get(name, k), want[k].get<double>(), 1e-6) << where;
      } else {
        EXPECT_NEAR(*reader.get(name), want.get<double>(), 1e-6) << where;
      }
    }
  }
}

}  // namespace
}  // namespace cf::mavlink
