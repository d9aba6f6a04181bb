#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cf/test/support.hpp"

namespace cf::test {
namespace {

TEST(CliValidate, PrintsFileLineKeyAndExitsOneForEveryBrokenFixture) {
  std::vector<std::string> argv{bin("cinefleet"), "validate"};
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(source("tests/fixtures/invalid"))) {
    argv.push_back(e.path().string());
    ++n;
  }
  const auto r = run_process(argv, std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_GE(n, 15);
  EXPECT_NE(r.output.find("battery_out_of_range.yaml:10: drones[0].battery: must be within [0, 1]"), std::string::npos)
      << r.output;
}

TEST(CliValidate, ValidMissionsExitZeroSilently) {
  const auto r = run_process(
      {bin("cinefleet"), "validate", source("missions/demo.yaml"), source("tests/missions/two_drones_one_event.yaml")},
      std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "");
}

TEST(CliPlan, ShowsThePlanAndItsConflictsBeforeFlight) {
  const auto r = run_process({bin("cinefleet"), "plan", source("tests/missions/avoidance/head_on.yaml"), "--set",
                              "planner.resolve_conflicts=true"},
                             std::chrono::seconds(30));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("mission avoid-head-on: 2 of 2 shots planned"), std::string::npos) << r.output;
  // Their ways home cross too, but the planner flies one of them higher.
  EXPECT_NE(r.output.find("1 planned conflict(s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("conflict resolved in the plan: west flies go-to-home at 21 m"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("planned conflict: west (eastbound) and east (westbound) come within"), std::string::npos)
      << r.output;
  // A separation of 0.5 m with the courses not counted leaves the two places where the plans truly meet
  // (head on, at one height, through one point: 0 m between grid samples): the shots and the ways home;
  // a mistyped key stops it.
  const auto close = run_process({bin("cinefleet"), "plan", source("tests/missions/avoidance/head_on.yaml"), "--set",
                                  "planner.conflict_separation=0.5", "--set", "planner.conflict_horizon=0"},
                                 std::chrono::seconds(30));
  EXPECT_NE(close.output.find("2 planned conflict(s)"), std::string::npos) << close.output;
  EXPECT_NE(close.output.find("west (eastbound) and east (westbound) come within 0.0 m"), std::string::npos)
      << close.output;
  EXPECT_NE(close.output.find("west (go-to-home) and east (go-to-home) come within 0.0 m"), std::string::npos)
      << close.output;
  const auto typo = run_process({bin("cinefleet"), "plan", source("tests/missions/avoidance/head_on.yaml"), "--set",
                                 "planner.conflict_seperation=3"},
                                std::chrono::seconds(30));
  EXPECT_NE(typo.exit_code, 0);
  EXPECT_NE(typo.output.find("unknown configuration key 'planner.conflict_seperation'"), std::string::npos)
      << typo.output;
}

TEST(CliImport, ConvertsAnOriginalMissionSaysWhatItFixedAndTheResultValidates) {
  TempDir dir;
  const auto r = run_process(
      {bin("cinefleet"), "import", source("tests/fixtures/multidrone/missions/04_kar_lateral_main_main.xml"), "-o",
       dir.file("m.yaml"), "--home", "-30,-20"},
      std::chrono::seconds(30));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("note: decimal commas read as decimal points"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 shots, 1 drones -> " + dir.file("m.yaml")), std::string::npos) << r.output;
  const std::string yaml = read_file(dir.file("m.yaml"));
  EXPECT_NE(yaml.find("home: {x: -30, y: -20}"), std::string::npos) << yaml;
  const auto v = run_process({bin("cinefleet"), "validate", dir.file("m.yaml")}, std::chrono::seconds(30));
  EXPECT_EQ(v.exit_code, 0) << v.output;
}

TEST(CliImport, ABrokenXmlIsRefusedAtItsLine) {
  TempDir dir;
  { std::ofstream(dir.file("bad.xml")) << "<mission eventRef=\"GO\">\n<shootingActionSequences>\n</mission>\n"; }
  const auto r = run_process({bin("cinefleet"), "import", dir.file("bad.xml")}, std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(dir.file("bad.xml") + ":2: mission: not valid XML"), std::string::npos) << r.output;
}

TEST(CliHelp, EveryExecutableHasHelp) {
  for (const std::string exe : {"cinefleet", "cinefleet-simulator", "cinefleet-mission-controller", "cinefleet-ual",
                                "cinefleet-shot-executor", "cinefleet-scheduler", "cinefleet-collision-avoidance"}) {
    const auto r = run_process({bin(exe), "--help"}, std::chrono::seconds(10));
    EXPECT_EQ(r.exit_code, 0) << exe;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << exe << r.output;
  }
}

TEST(ComponentConfig, UnknownKeyStopsStartUpWithItsName) {
  const auto r = run_process({bin("cinefleet-scheduler"), "--drone", "x", "--set", "scheduler.min_batery=0.3"},
                             std::chrono::seconds(10));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown configuration key 'scheduler.min_batery'"), std::string::npos) << r.output;
}

// A run with manual events: the director's `cinefleet event` starts the shots; `topics`, `echo` and
// `status` see the running mission.
TEST(CliLive, EventEchoTopicsAndStatusOnARunningMission) {
  TempDir dir;
  const int domain = unique_domain_id();
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string log = dir.file("run.out");
    freopen(log.c_str(), "w", stdout);
    freopen(log.c_str(), "a", stderr);
    execl(bin("cinefleet").c_str(), "cinefleet", "run", "--no-record",
          source("tests/missions/two_drones_one_event.yaml").c_str(), "--speed", "4", "--manual-events", "--domain",
          std::to_string(domain).c_str(), "--out", dir.file("run").c_str(), "--timeout", "200", nullptr);
    _exit(127);
  }
  const std::string d = std::to_string(domain);
  // The drones wait at their start poses: expected_at (14 s) passes without the event.
  std::this_thread::sleep_for(std::chrono::seconds(6));  // 24 s of mission time at 4x
  const auto topics = run_process({bin("cinefleet"), "topics", "--domain", d}, std::chrono::seconds(20));
  const auto echo =
      run_process({bin("cinefleet"), "echo", "cinefleet/fleet_state", "--count", "3", "--seconds", "10", "--domain", d},
                  std::chrono::seconds(20));
  const auto status = run_process({bin("cinefleet"), "status", "--domain", d}, std::chrono::seconds(20));
  const auto event = run_process({bin("cinefleet"), "event", "GO", "--domain", d}, std::chrono::seconds(20));
  const auto again = run_process({bin("cinefleet"), "event", "NOT_AN_EVENT", "--domain", d, "--timeout", "2"},
                                 std::chrono::seconds(20));
  int status_code = 0;
  for (int i = 0; i < 900 && waitpid(pid, &status_code, WNOHANG) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (waitpid(pid, &status_code, WNOHANG) == 0) kill(pid, SIGTERM), waitpid(pid, &status_code, 0);

  EXPECT_EQ(topics.exit_code, 0) << topics.output;
  EXPECT_NE(topics.output.find("cinefleet/plan"), std::string::npos);
  EXPECT_NE(topics.output.find("cinefleet::msg::Plan"), std::string::npos);
  EXPECT_NE(topics.output.find("mission-controller"), std::string::npos) << topics.output;
  ASSERT_EQ(echo.exit_code, 0) << echo.output;
  const auto first = nlohmann::json::parse(echo.output.substr(0, echo.output.find('\n')));
  EXPECT_TRUE(first["drone_id"] == "alpha" || first["drone_id"] == "bravo");
  EXPECT_EQ(first["position"].size(), 3u);
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("mission two-drones-one-event: running"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("flying-auto"), std::string::npos) << status.output;
  EXPECT_EQ(event.exit_code, 0) << event.output;
  EXPECT_NE(event.output.find("event GO raised at mission time"), std::string::npos);
  EXPECT_EQ(again.exit_code, 1);
  ASSERT_TRUE(WIFEXITED(status_code));
  EXPECT_EQ(WEXITSTATUS(status_code), 0) << read_file(dir.file("run.out"));
  const auto report = nlohmann::json::parse(read_file(dir.file("run/report.json")));
  ASSERT_EQ(report["events"].size(), 1u);
  EXPECT_EQ(report["events"][0]["source"], "manual");
  EXPECT_GT(report["events"][0]["time"].get<double>(), 20.0);  // not at expected_at: when the director said so
  EXPECT_TRUE(report["completed"].get<bool>());
}

}  // namespace
}  // namespace cf::test
