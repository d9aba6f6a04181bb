// Components hosted together (ADR 0010). cinefleet-host refuses what it cannot host before
// anything starts, and a mission flown in the composed layouts is the mission flown in processes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

TEST(ComponentHost, AComponentItDoesNotKnowIsRefusedWithTheNamesItHosts) {
  // Act
  const auto r = run_process({bin("cinefleet-host"), "--component", "ual", "--drone", "d1", "--component", "autopilot"},
                             std::chrono::seconds(10));
  // Assert
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no component 'autopilot' to host (this host has: mission-controller, event-detector, "
                          "simulator, ual, target-tracker, shot-executor, scheduler, collision-avoidance, "
                          "visual-detector)"),
            std::string::npos)
      << r.output;
}

TEST(ComponentHost, ComponentsThatWouldNeedTwoParticipantsAreRefusedNamingTheKey) {
  // Act: the scheduler on the built-in profiles, the vehicle layer on another participant profile.
  const auto r = run_process({bin("cinefleet-host"), "--component", "scheduler", "--drone", "d1", "--component", "ual",
                              "--drone", "d1", "--set", "dds.participant_profile=cinefleet_lte_participant"},
                             std::chrono::seconds(10));
  // Assert
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ual-d1 and scheduler-d1 differ in dds.participant_profile: components hosted together "
                          "share one participant"),
            std::string::npos)
      << r.output;
}

TEST(ComponentHost, AnUnknownSettingStopsStartUpNamingTheComponentAndTheKey) {
  // Act
  const auto r = run_process({bin("cinefleet-host"), "--component", "scheduler", "--drone", "d1", "--component",
                              "shot-executor", "--drone", "d1", "--set", "shot_executor.gimbal_gain=2"},
                             std::chrono::seconds(10));
  // Assert
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("shot-executor-d1: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("shot_executor.gimbal_gain"), std::string::npos) << r.output;
}

TEST(ComponentHost, EachComponentHasItsOwnHelp) {
  // Act
  const auto r = run_process({bin("cinefleet-host"), "--component", "simulator", "--help"}, std::chrono::seconds(10));
  // Assert: the simulator's own options, and the host's per-component ones.
  EXPECT_EQ(r.exit_code, 0) << r.output;
  for (const std::string option : {"--mission", "--truth-dir", "--as", "--log-file", "--config", "--set"}) {
    EXPECT_NE(r.output.find(option), std::string::npos) << option << "\n" << r.output;
  }
}

// The mission of RunMission.TwoDronesStartTheirEventShotsTogether..., in each composed layout: the same
// figures, each component's log its own, and the process count of the layout.
class ComposedLayout : public ::testing::TestWithParam<std::pair<std::string, int>> {};

TEST_P(ComposedLayout, FliesTheMissionAsSeparateProcessesDoAndEachComponentLogsOnItsOwn) {
  // Arrange
  const auto& [layout, processes] = GetParam();
  TempDir dir;
  // Act
  const auto r = run_process(
      {bin("cinefleet"), "run", "--no-record", source("tests/missions/two_drones_one_event.yaml"), "--layout", layout,
       "--speed", "4", "--domain", std::to_string(unique_domain_id()), "--out", dir.path(), "--timeout", "150"},
      std::chrono::seconds(120));
  // Assert: every process exited 0 (a signal would fail the run) ...
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("in " + std::to_string(processes) + " processes (layout " + layout + ")"), std::string::npos)
      << r.output;
  // ... the shots as in separate processes: together at the event, on the controllers' bar ...
  const json report = json::parse(read_file(dir.file("report.json")));
  EXPECT_TRUE(report["completed"].get<bool>());
  for (const std::string id : {"hover", "track"}) {
    const json* s = report_shot(report, id);
    ASSERT_NE(s, nullptr) << id;
    EXPECT_EQ((*s)["status"], "done") << s->dump();
    EXPECT_LT((*s)["position_error_rms_settled_m"].get<double>(), 0.3) << s->dump();
    EXPECT_LT((*s)["pointing_error_rms_settled_deg"].get<double>(), 1.0) << s->dump();
  }
  EXPECT_LT(report["event_start_skew_ms"]["GO"].get<double>(), 50.0);
  // ... and each hosted component wrote its own log, every line under its own name.
  for (const std::string name : {"scheduler-alpha", "ual-bravo", "shot-executor-alpha", "mission-controller"}) {
    const std::string log = read_file(dir.file("logs/" + name + ".log"));
    EXPECT_NE(log.find("] stopped"), std::string::npos) << name << ":\n" << log;
    const std::regex line(R"(^\[[0-9:.]+\] \[([^\]]+)\])");
    std::istringstream lines(log);
    for (std::string l; std::getline(lines, l);) {
      std::smatch m;
      if (std::regex_search(l, m, line)) {
        EXPECT_EQ(m[1], name) << l;
      }
    }
  }
  EXPECT_NE(read_file(dir.file("logs/scheduler-alpha.log")).find("plan revision 1 with"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Layouts, ComposedLayout,
                         ::testing::Values(std::make_pair(std::string("per-drone"), 3),
                                           std::make_pair(std::string("single"), 1)),
                         [](const auto& param_info) {
                           std::string name = param_info.param.first;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

}  // namespace
}  // namespace cf::test
