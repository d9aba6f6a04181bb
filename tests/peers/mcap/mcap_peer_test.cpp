// A recording of missions/demo.yaml made by `cinefleet record` beside
// the run, read by npm's @mcap/core (every record as a stream with its CRCs checked, then through the
// summary and index) and every message decoded by @foxglove/omgidl-serialization with the channel's
// own schema; the samples `cinefleet echo` printed live during the run are found among them, every
// field equal. The packages are installed at test time into the build folder (never linked); skipped,
// saying why, where npm cannot be reached.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cf/test/background_mission.hpp"
#include "cf/test/npm_peer.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The topics sampled live: the fleet's and a drone's on-board ones, small and large, keyed or not.
const std::vector<std::string> kEchoed{
    "cinefleet/fleet_state", "cinefleet/mission_status", "cinefleet/action_status", "cinefleet/target_estimate",
    "cinefleet/plan",        "onboard/vehicle_state",    "onboard/gimbal_state",    "cinefleet/event"};

class McapPeer : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path npm_dir = CF_NPM_PEERS_DIR;
    const auto why =
        install_npm_packages(npm_dir.string(), {"@mcap/core@2.2.2", "@foxglove/omgidl-serialization@1.0.3",
                                                "@foxglove/omgidl-parser@1.1.0", "fzstd@0.1.1", "@foxglove/crc@0.0.3"});
    if (!why.empty()) GTEST_SKIP() << why;
    script_ = (npm_dir / "mcap_reader.mjs").string();
    fs::copy_file(source("tests/peers/mcap/reader.mjs"), script_, fs::copy_options::overwrite_existing);
  }
  std::string script_;
};

TEST_F(McapPeer, ReadsEveryRecordAndDecodesEveryMessageToTheValuesEchoedLive) {
  // Arrange: the run, its recorder up while the run's processes start; the echoes once it flies (its
  // mission time 20 s: the samples they print are the run's, not the first ones discovery may race).
  TempDir dir;
  BackgroundMission mission(source("missions/demo.yaml"), {"--speed", "4"});
  const auto dds = std::vector<std::string>{"--domain", std::to_string(mission.domain())};
  const std::string recording = dir.file("run.mcap");
  std::vector<std::string> record{bin("cinefleet"), "record", "-o", recording};
  record.insert(record.end(), dds.begin(), dds.end());
  const int recorder = start_process(record, dir.file("record.log"));
  // Act
  ASSERT_TRUE(reach_mission_time(mission.domain(), 20.0));
  std::vector<int> echoes;
  for (std::size_t i = 0; i < kEchoed.size(); ++i) {
    std::vector<std::string> echo{bin("cinefleet"), "echo", kEchoed[i], "--count", "15", "--seconds", "60"};
    echo.insert(echo.end(), dds.begin(), dds.end());
    echoes.push_back(start_process(echo, dir.file("echo" + std::to_string(i) + ".jsonl")));
  }
  const auto& flown = mission.finish();
  stop_process(recorder);  // SIGTERM: the recording is closed whole
  for (const int pid : echoes) stop_process(pid);
  std::vector<std::string> node{"/usr/bin/env", "node", script_, recording};
  for (std::size_t i = 0; i < kEchoed.size(); ++i)
    node.push_back(kEchoed[i] + "=" + dir.file("echo" + std::to_string(i) + ".jsonl"));
  const auto read = run_process(node, std::chrono::seconds(120));
  // Assert
  ASSERT_EQ(flown.exit_code, 0) << flown.output;
  ASSERT_EQ(read.exit_code, 0) << read.output << read_file(dir.file("record.log"));
  const json r = json::parse(last_json_line(read.output));
  std::cout << read_file(dir.file("record.log")) << r["stream"].dump() << "\n" << r["indexed"].dump() << "\n";
  // The stream: whole, every CRC checked and present.
  EXPECT_FALSE(r["stream"].contains("error")) << r["stream"];
  EXPECT_TRUE(r["stream"]["done"].get<bool>());
  EXPECT_TRUE(r["stream"]["footer"].get<bool>());
  EXPECT_NE(r["stream"]["data_section_crc"], 0);
  EXPECT_NE(r["stream"]["summary_crc"], 0);
  EXPECT_TRUE(r["stream"]["summary_crc_ok"].get<bool>());
  EXPECT_TRUE(r["stream"]["data_section_crc_ok"].get<bool>());
  // The index: every message, as many as the statistics and the stream say; a chunk index per chunk.
  const auto messages = r["indexed"]["messages"].get<std::uint64_t>();
  EXPECT_GT(messages, 20000u);
  EXPECT_EQ(r["stream"]["messages"].get<std::uint64_t>(), messages);
  EXPECT_EQ(r["indexed"]["statistics"].get<std::uint64_t>(), messages);
  EXPECT_GT(r["indexed"]["chunks"].get<int>(), 10);
  EXPECT_TRUE(r["decode_errors"].empty()) << r["decode_errors"];
  // Every topic the run used is a channel (each drone's partition its own), plus the derived ones.
  for (const std::string channel : {"/cinefleet/plan", "/drone1/onboard/vehicle_state", "/drone2/cinefleet/fleet_state",
                                    "/foxglove/drones/drone1/fix", "/foxglove/scene"})
    EXPECT_TRUE(r["channels"].contains(channel)) << channel << " not in " << r["channels"].dump();
  EXPECT_EQ(r["channels"]["/drone1/onboard/vehicle_state"]["schema"], "cinefleet::msg::DroneState");
  // The live samples: each found, field by field.
  for (const auto& topic : kEchoed) {
    const auto& e = r["echoes"][topic];
    std::cout << topic << ": " << e.dump() << "\n";
    EXPECT_GT(e["echoed"].get<int>(), 0) << topic << ": echo printed nothing";
    EXPECT_EQ(e["found"], e["echoed"]) << topic << ": " << e.dump();
    EXPECT_GE(e["fields"].get<int>(), e["found"].get<int>() * 2) << topic;
  }
}

TEST_F(McapPeer, ARecordingKilledMidRunIsRecoveredToAFileTheReadersAcceptWithEveryWholeChunk) {
  // Arrange: recording a run, SIGKILLed at its mission time 40 s (no summary, no footer, a chunk half
  // filled), chunks on disk every 0.5 s.
  TempDir dir;
  BackgroundMission mission(source("missions/demo.yaml"), {"--speed", "4"});
  const std::string killed = dir.file("killed.mcap"), recovered = dir.file("recovered.mcap");
  const int recorder = start_process(
      {bin("cinefleet"), "record", "-o", killed, "--flush", "0.5", "--domain", std::to_string(mission.domain())},
      dir.file("record.log"));
  ASSERT_TRUE(reach_mission_time(mission.domain(), 40.0));
  const auto killed_at = std::chrono::system_clock::now();
  ::kill(recorder, SIGKILL);
  ::waitpid(recorder, nullptr, 0);
  // Act
  const auto info = run_process({bin("cinefleet"), "info", killed}, std::chrono::seconds(60));
  const auto recover =
      run_process({bin("cinefleet"), "record", "--recover", killed, "-o", recovered}, std::chrono::seconds(60));
  const auto read = run_process({"/usr/bin/env", "node", script_, recovered}, std::chrono::seconds(120));
  (void)mission.finish();
  // Assert: the killed file is not indexed; what it held up to its last whole chunk is in the recovered
  // one, which the readers take whole, every message decoded.
  ASSERT_EQ(info.exit_code, 0) << info.output;
  std::cout << info.output.substr(0, info.output.find('\n')) << "\n" << recover.output;
  EXPECT_NE(info.output.find("NOT indexed"), std::string::npos) << info.output;
  ASSERT_EQ(recover.exit_code, 0) << recover.output;
  ASSERT_EQ(read.exit_code, 0) << read.output;
  const json r = json::parse(last_json_line(read.output));
  EXPECT_TRUE(r["stream"]["done"].get<bool>()) << r["stream"];
  EXPECT_TRUE(r["stream"]["summary_crc_ok"].get<bool>());
  EXPECT_TRUE(r["stream"]["data_section_crc_ok"].get<bool>());
  EXPECT_TRUE(r["decode_errors"].empty()) << r["decode_errors"];
  const auto messages = r["indexed"]["messages"].get<std::uint64_t>();
  EXPECT_GT(messages, 5000u);
  EXPECT_NE(info.output.find(" " + std::to_string(messages) + " messages in "), std::string::npos)
      << "the recovered file holds " << messages << " messages; the killed one: " << info.output;
  EXPECT_NE(recover.output.find(std::to_string(messages) + " messages"), std::string::npos) << recover.output;
  // Everything up to at most a chunk (0.5 s) before the kill.
  const double lost = std::chrono::duration<double>(killed_at.time_since_epoch()).count() -
                      r["indexed"]["last_log_time_ns"].get<double>() * 1e-9;
  std::cout << "the last recovered message was received " << lost << " s before the kill\n";
  EXPECT_GE(lost, 0.0);
  EXPECT_LT(lost, 0.5 + 0.25);
  const auto recovered_info = run_process({bin("cinefleet"), "info", recovered}, std::chrono::seconds(60));
  EXPECT_NE(recovered_info.output.find("indexed (summary and footer)"), std::string::npos) << recovered_info.output;
}

}  // namespace
}  // namespace cf::test
