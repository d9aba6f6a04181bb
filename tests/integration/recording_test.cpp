// `cinefleet run` records missions/demo.yaml by default (OUT/run.mcap);
// `cinefleet replay` of that recording at 4x on another domain is seen by `cinefleet echo` as the very
// samples the recording holds (`cinefleet echo --from`), in their order; `cinefleet report MISSION
// FILE.mcap` gives back the live run's report: the same shots, events and statuses, errors within 1 %.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cf/test/background_mission.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

struct Echoed {
  std::string topic;
  std::string drone;  // an on-board topic's drone
};

// Fleet and on-board topics, reliable and best effort, keyed per drone, per action, per event, and the
// mission log (large samples).
const std::vector<Echoed> kEchoed{{"cinefleet/fleet_state", ""},    {"cinefleet/action_status", ""},
                                  {"cinefleet/mission_status", ""}, {"cinefleet/event", ""},
                                  {"cinefleet/mission_log", ""},    {"onboard/vehicle_state", "drone1"},
                                  {"sim/drone_truth", "drone2"},    {"cinefleet/target_estimate", ""}};

// A topic's samples as echo printed them, by writer: DDS orders a writer's samples, not two writers'
// (each drone writes its own partition's).
std::map<std::string, std::vector<std::string>> by_writer(const std::string& lines) {
  std::map<std::string, std::vector<std::string>> out;
  std::istringstream in(lines);
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) continue;  // a log line
    out[j.value("drone_id", j.value("estimator_drone", std::string()))].push_back(line);
  }
  return out;
}

std::size_t count(const std::map<std::string, std::vector<std::string>>& m) {
  std::size_t n = 0;
  for (const auto& [w, v] : m) n += v.size();
  return n;
}

void expect_within_percent(const json& live, const json& rebuilt, const std::string& field, const std::string& what) {
  if (!live.contains(field) || live[field].is_null()) {
    EXPECT_TRUE(!rebuilt.contains(field) || rebuilt[field].is_null()) << what << " " << field;
    return;
  }
  ASSERT_TRUE(rebuilt.contains(field) && rebuilt[field].is_number()) << what << " " << field << ": " << rebuilt;
  const double a = live[field].get<double>(), b = rebuilt[field].get<double>();
  EXPECT_LE(std::abs(a - b), 0.001 * std::abs(a) + 1e-6) << what << " " << field << ": live " << a << ", rebuilt " << b;
}

TEST(Recording, AReplayAt4xIsEchoedAsRecordedAndTheReportFromTheRecordingIsTheLiveOne) {
  // Arrange: the run, recorded by `cinefleet run` itself, beside two busy loops (a loaded host: the
  // recorder must lose nothing the report reads all the same).
  std::optional<BusyLoops> load(2);
  BackgroundMission mission(source("missions/demo.yaml"), {"--speed", "4"}, std::chrono::seconds(120),
                            BackgroundMission::Recorded::Yes);
  const auto& flown = mission.finish();
  load.reset();
  ASSERT_EQ(flown.exit_code, 0) << flown.output;
  const std::string recording = mission.dir().file("out/run.mcap");
  ASSERT_TRUE(std::filesystem::exists(recording)) << flown.output;
  EXPECT_NE(flown.output.find("recording: " + recording), std::string::npos) << flown.output;
  const json live = json::parse(mission.out("report.json"));
  const auto info = run_process({bin("cinefleet"), "info", recording}, std::chrono::seconds(60));
  const TempDir dir;
  const int replay_domain = unique_domain_id();
  const std::vector<std::string> on_replay_domain{"--domain", std::to_string(replay_domain)};

  // Act: the report from the recording; echoes on a fresh domain, then the replay at 4x into it.
  const auto rebuilt_run =
      run_process({bin("cinefleet"), "report", source("missions/demo.yaml"), recording, "--out", dir.file("rebuilt")},
                  std::chrono::seconds(120));
  std::vector<int> echoes;
  for (std::size_t i = 0; i < kEchoed.size(); ++i) {
    std::vector<std::string> echo{bin("cinefleet"), "echo", kEchoed[i].topic};
    if (!kEchoed[i].drone.empty()) echo.insert(echo.end(), {"--drone", kEchoed[i].drone});
    echo.insert(echo.end(), on_replay_domain.begin(), on_replay_domain.end());
    echoes.push_back(start_process(echo, dir.file("echo" + std::to_string(i) + ".jsonl")));
  }
  std::vector<std::string> replay{bin("cinefleet"), "replay", recording, "--speed", "4", "--lead", "3"};
  replay.insert(replay.end(), on_replay_domain.begin(), on_replay_domain.end());
  const auto replayed = run_process(replay, std::chrono::seconds(120));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  for (const int pid : echoes) stop_process(pid);

  // Assert: the replay's samples, each topic's from each writer, as the recording holds them.
  ASSERT_EQ(replayed.exit_code, 0) << replayed.output;
  std::cout << replayed.output;
  for (std::size_t i = 0; i < kEchoed.size(); ++i) {
    std::vector<std::string> from{bin("cinefleet"), "echo", kEchoed[i].topic, "--from", recording};
    if (!kEchoed[i].drone.empty()) from.insert(from.end(), {"--drone", kEchoed[i].drone});
    const auto recorded = run_process(from, std::chrono::seconds(60));
    ASSERT_EQ(recorded.exit_code, 0) << kEchoed[i].topic << ": " << recorded.output;
    const auto expected = by_writer(recorded.output);
    const auto seen = by_writer(read_file(dir.file("echo" + std::to_string(i) + ".jsonl")));
    std::cout << kEchoed[i].topic << ": " << count(expected) << " recorded, " << count(seen)
              << " echoed from the replay\n";
    EXPECT_GT(count(expected), 0U) << kEchoed[i].topic;
    EXPECT_EQ(seen, expected) << kEchoed[i].topic;
  }
  // A second replay onto a domain a replay is writing to is refused: it would mix two flights.
  const int busy_domain = unique_domain_id();
  const int first = start_process({bin("cinefleet"), "replay", recording, "--topics", "cinefleet/mission_status",
                                   "--lead", "0.2", "--domain", std::to_string(busy_domain)},
                                  dir.file("first-replay.log"));
  const auto second = run_process(
      {bin("cinefleet"), "replay", recording, "--topics", "cinefleet/*", "--domain", std::to_string(busy_domain)},
      std::chrono::seconds(60));
  stop_process(first);
  EXPECT_EQ(second.exit_code, 1) << second.output;
  EXPECT_NE(second.output.find("has a live writer of cinefleet/mission_status"), std::string::npos) << second.output;
  // Nothing lost between the writers and the recording.
  ASSERT_EQ(info.exit_code, 0) << info.output;
  std::cout << info.output;
  EXPECT_NE(info.output.find("dropped: 0 samples on the way"), std::string::npos) << info.output;
  // The report from the recording: the live one's shots, events, statuses; its figures within 0.1 %.
  ASSERT_EQ(rebuilt_run.exit_code, 0) << rebuilt_run.output;
  std::cout << rebuilt_run.output;
  const json rebuilt = json::parse(read_file(dir.file("rebuilt/report.json")));
  EXPECT_TRUE(rebuilt["ground_truth"].get<bool>());
  EXPECT_EQ(rebuilt["final_state"], live["final_state"]);
  EXPECT_EQ(rebuilt["events"], live["events"]);
  EXPECT_EQ(rebuilt["contingencies"], live["contingencies"]);
  ASSERT_EQ(rebuilt["shots"].size(), live["shots"].size());
  for (const auto& shot : live["shots"]) {
    const std::string id = shot["id"];
    const json* r = report_shot(rebuilt, id);
    ASSERT_NE(r, nullptr) << id;
    // Every figure of the shot: numbers (and each of a series, second by second) within 0.1 %, the rest
    // (statuses, sources, words) the same.
    for (const auto& [field, value] : shot.items()) {
      const json rebuilt_value = (*r).value(field, json());
      if (value.is_number()) {
        expect_within_percent(shot, *r, field, id);
      } else if (value.is_array() && !value.empty() && value.front().is_number()) {
        ASSERT_TRUE(rebuilt_value.is_array() && rebuilt_value.size() == value.size()) << id << " " << field;
        for (std::size_t k = 0; k < value.size(); ++k)
          expect_within_percent(json{{"v", value[k]}}, json{{"v", rebuilt_value[k]}}, "v", id + " " + field);
      } else {
        EXPECT_EQ(rebuilt_value, value) << id << " " << field;
      }
    }
    std::cout << id << ": position RMS " << shot.value("position_error_rms_m", 0.0) << " live, "
              << r->value("position_error_rms_m", 0.0) << " from the recording\n";
  }
  ASSERT_EQ(rebuilt["drones"].size(), live["drones"].size());
  for (std::size_t i = 0; i < live["drones"].size(); ++i) {
    EXPECT_EQ(rebuilt["drones"][i]["landed"], live["drones"][i]["landed"]);
    EXPECT_EQ(rebuilt["drones"][i]["flight_state_end"], live["drones"][i]["flight_state_end"]);
    expect_within_percent(live["drones"][i], rebuilt["drones"][i], "distance_m", live["drones"][i]["id"]);
  }
  expect_within_percent(live, rebuilt, "min_separation_m", "mission");
  EXPECT_NEAR(rebuilt["speed"].get<double>(), 4.0, 0.1);
}

}  // namespace
}  // namespace cf::test
