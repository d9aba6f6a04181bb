// Bad wire input. While a mission flies, cinefleet-wire-fuzzer (tests/tools/fuzz), a foreign
// participant, writes 61 bad samples on every topic of the table (random bytes, flipped, cut short,
// forged lengths, invalid booleans and enumerators, NaNs, one sample over its type's bound) and
// announces a topic not in the table and a table topic with another type. Every component must drop and
// count all of it, and the mission must fly as without it.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cf/test/background_mission.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

const std::vector<std::string> kComponentLogs{"mission-controller",
                                              "scheduler-drone1",
                                              "scheduler-drone2",
                                              "shot-executor-drone1",
                                              "shot-executor-drone2",
                                              "ual-drone1",
                                              "ual-drone2",
                                              "simulator",
                                              "collision-avoidance-drone1",
                                              "collision-avoidance-drone2",
                                              "target-tracker-drone1",
                                              "target-tracker-drone2"};

// The "bad wire input dropped: ..." line a component logs when it stops, or empty.
std::string wire_summary(const std::string& log) {
  const auto at = log.find("bad wire input dropped: ");
  return at == std::string::npos ? std::string() : log.substr(at, log.find('\n', at) - at);
}

TEST(WireFuzz, BadSamplesOnEveryTopicAreDroppedAndCountedAndTheMissionFliesAsWithout) {
  // Arrange: tests/missions/link_outage.yaml at 4x, the ground raising GO (t=16) and LATER (t=34).
  BackgroundMission run(source("tests/missions/link_outage.yaml"), {"--speed", "4"});

  // Act: from t=6 s (the plans are flown, GO is to come), the fuzzer, seeded.
  const bool reached = reach_mission_time(run.domain(), 6.0);
  const auto fuzz = run_process({bin("cinefleet-wire-fuzzer"), "--domain", std::to_string(run.domain()), "--seed", "7"},
                                std::chrono::seconds(60));
  const ProcessResult& ran = run.finish();

  // Assert: the fuzzer's writers reached the readers of every topic this run reads (nobody here reads
  // the camera's topics: no vision in this mission; nor, in a run unrecorded and without a dashboard,
  // the mission log and the simulator's truth).
  ASSERT_TRUE(reached) << ran.output;
  ASSERT_EQ(fuzz.exit_code, 0) << fuzz.output;
  const json sent = json::parse(last_json_line(fuzz.output));
  std::cout << "fuzzer sent " << sent["sent"] << " samples on " << sent["topics"].size() << " topics\n";
  EXPECT_GE(sent["sent"].get<int>(), 28 * 61) << sent.dump();
  for (const auto& topic : sent["unmatched"]) {
    EXPECT_TRUE(topic == "cinefleet/camera_state" || topic == "onboard/camera_image" ||
                topic == "cinefleet/mission_log" || topic == "sim/drone_truth" || topic == "sim/target_truth")
        << sent.dump();
  }
  // The mission flew as without it: completed, every shot done, started at its event's time.
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  const json report = json::parse(run.out("report.json"));
  EXPECT_EQ(report["final_state"], "completed") << report["message"];
  for (const auto& [id, when] : std::vector<std::pair<std::string, double>>{
           {"hover-1", 16.0}, {"track-2", 16.0}, {"later-1", 34.0}, {"later-2", 34.0}}) {
    const json* s = report_shot(report, id);
    ASSERT_NE(s, nullptr) << id;
    EXPECT_EQ((*s)["status"], "done") << s->dump();
    EXPECT_NEAR((*s)["scheduled_start"].get<double>(), when, 0.2) << s->dump();
    // drone2 reaches later-2's start 0.7 s after LATER in this mission, fuzzed or not ("ready late").
    const bool on_time = (*s)["start"].get<double>() - (*s)["scheduled_start"].get<double>() < 0.2;
    EXPECT_TRUE(on_time || (*s)["reason"].get<std::string>().rfind("ready late", 0) == 0) << s->dump();
  }
  // Every component stopped normally and counted what it dropped; its log stayed printable.
  for (const auto& name : kComponentLogs) {
    const std::string log = run.out("logs/" + name + ".log");
    EXPECT_NE(log.find("] stopped"), std::string::npos) << name << ":\n" << log;
    const std::string summary = wire_summary(log);
    EXPECT_NE(summary.find("foreign endpoints on cinefleet/not_in_the_table (cinefleet::msg::Plan): 1"),
              std::string::npos)
        << name << ": " << summary;
    EXPECT_NE(summary.find("foreign endpoints on cinefleet/plan (fuzz::NotAPlan): 1"), std::string::npos)
        << name << ": " << summary;
    EXPECT_TRUE(std::none_of(log.begin(), log.end(), [](char c) { return c != '\n' && c >= 0 && c < 0x20; }))
        << name << " has control bytes in its log";
    std::cout << name << ": " << summary.substr(0, 160) << "\n";
  }
  // The readers' types: each counted undecodable and oversized samples of what it reads.
  const std::regex counted(R"(cinefleet::msg::(\w+): ([1-9]\d*) undecodable, ([1-9]\d*) oversized)");
  for (const auto& [name, type] :
       std::vector<std::pair<std::string, std::string>>{{"scheduler-drone1", "Plan"},
                                                        {"scheduler-drone1", "Event"},
                                                        {"mission-controller", "EventRequest"},
                                                        {"mission-controller", "SchedulerStatus"},
                                                        {"ual-drone1", "VehicleCommand"},
                                                        {"simulator", "VelocitySetpoint"}}) {
    const std::string summary = wire_summary(run.out("logs/" + name + ".log"));
    bool found = false;
    for (std::sregex_iterator it(summary.begin(), summary.end(), counted), end; it != end; ++it) {
      found = found || (*it)[1] == type;
    }
    EXPECT_TRUE(found) << name << " counted no bad " << type << ": " << summary;
  }
  // What decoded but was not valid went to the readers' validators, and was dropped there.
  const std::string controller = run.out("logs/mission-controller.log");
  EXPECT_NE(controller.find("dropped sample #1 on cinefleet/scheduler_status"), std::string::npos) << controller;
}

}  // namespace
}  // namespace cf::test
