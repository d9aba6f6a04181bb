// Issue 20, the end-to-end browser test: Debian's headless Chromium driven by Debian's python3-selenium
// (tests/peers/browser/dashboard_e2e.py) on the dashboard of a live missions/demo.yaml run with
// --manual-events. The page draws both drones where their fleet state put them, within 1 s; START_RACE
// pressed on the page starts the shots (the report's START_RACE within 0.5 s of the click); the alarm
// button lands the drone it names; a drone's camera is shown. Screenshots are kept in the test's output folder
// (CF_KEEP_TEST_DIRS) and their paths printed. Skipped, saying why, where Chromium or its driver is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cf/test/background_mission.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

constexpr double kSpeed = 2.0;

// The fleet states echo printed, by drone: stamp -> (x, y).
std::map<std::string, std::map<double, std::pair<double, double>>> fleet_states(const std::string& lines) {
  std::map<std::string, std::map<double, std::pair<double, double>>> out;
  std::istringstream in(lines);
  for (std::string line; std::getline(in, line);) {
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.contains("drone_id")) continue;
    out[j["drone_id"]][j["stamp"].get<double>()] = {j["position"][0].get<double>(), j["position"][1].get<double>()};
  }
  return out;
}

TEST(DashboardBrowser, ThePageShowsTheDronesRaisesTheEventAndLandsTheDroneItsAlarmNames) {
  for (const char* needed : {"/usr/bin/chromium", "/usr/bin/chromedriver"})
    if (!std::filesystem::exists(needed))
      GTEST_SKIP() << needed << " is not installed (apt-get install chromium chromium-driver)";
  // Arrange: the run, its dashboard on a port of this test's own; fleet states echoed meanwhile.
  const std::string port = std::to_string(18000 + unique_domain_id());
  BackgroundMission mission(source("missions/demo.yaml"), {"--speed", "2", "--manual-events", "--dashboard=" + port},
                            std::chrono::seconds(200));
  ASSERT_TRUE(reach_mission_time(mission.domain(), 2.0));
  const TempDir shots;
  const int echo = start_process({bin("cinefleet"), "echo", "cinefleet/fleet_state", "--seconds", "40", "--domain",
                                  std::to_string(mission.domain())},
                                 shots.file("fleet_state.jsonl"));
  // Act
  const auto page = run_process({"/usr/bin/python3", source("tests/peers/browser/dashboard_e2e.py"),
                                 "http://127.0.0.1:" + port + "/", shots.path(), "drone2"},
                                std::chrono::seconds(180));
  stop_process(echo);
  const auto& flown = mission.finish();
  // Assert
  ASSERT_EQ(page.exit_code, 0) << page.output;
  const json r = json::parse(last_json_line(page.output));
  if (r.contains("skipped")) GTEST_SKIP() << r["skipped"].get<std::string>();
  std::cout << "screenshots: " << shots.path() << "/dashboard-*.png\n";
  EXPECT_TRUE(r["errors"].empty()) << r["errors"];
  EXPECT_TRUE(r.value("browser_log", json::array()).empty()) << r["browser_log"];
  // 1. Both drones where their fleet state put them (the same sample), shown within 1 s of its stamp.
  const auto states = fleet_states(read_file(shots.file("fleet_state.jsonl")));
  std::size_t matched = 0;
  double worst_lag = 0.0;
  for (const auto& sample : r["samples"]) {
    ASSERT_EQ(sample["drones"].size(), 2U) << sample;
    for (const auto& d : sample["drones"]) {
      const double lag = (sample["now"].get<double>() - d["stamp"].get<double>()) / kSpeed;  // wall seconds
      worst_lag = std::max(worst_lag, lag);
      const auto& by_stamp = states.at(d["id"].get<std::string>());
      const auto it = by_stamp.find(d["stamp"].get<double>());
      if (it == by_stamp.end()) continue;  // a sample echo missed (best effort) or printed outside its span
      ++matched;
      EXPECT_DOUBLE_EQ(it->second.first, d["x"].get<double>()) << d;
      EXPECT_DOUBLE_EQ(it->second.second, d["y"].get<double>()) << d;
    }
  }
  std::cout << "page samples matched to echoed fleet states: " << matched << " of " << 2 * r["samples"].size()
            << ", worst lag " << worst_lag << " s\n";
  EXPECT_GE(matched, r["samples"].size());  // at least half: echo is best effort too
  EXPECT_LT(worst_lag, 1.0);
  // drone1's camera in the page: the simulator's 640x480 frames, a recent one.
  EXPECT_EQ(r["camera"]["width"], 640) << r["camera"];
  EXPECT_EQ(r["camera"]["height"], 480) << r["camera"];
  EXPECT_LT(r["camera"]["now"].get<double>() - r["camera"]["stamp"].get<double>(), 2.0 * kSpeed) << r["camera"];
  // 2. START_RACE from the page: raised once, within 0.5 s of the click (mission time).
  ASSERT_EQ(flown.exit_code == 0 || flown.exit_code == 1, true) << flown.output;
  const json report = json::parse(mission.out("report.json"));
  const json* start = nullptr;
  for (const auto& e : report["events"])
    if (e["id"] == "START_RACE") start = &e;
  ASSERT_NE(start, nullptr) << report["events"];
  EXPECT_EQ((*start)["source"], "manual");
  const double after_confirm = (*start)["time"].get<double>() - r["start_race_confirmed_at"].get<double>();
  std::cout << "START_RACE raised " << after_confirm << " s (mission) after the director confirmed it\n";
  EXPECT_GE(after_confirm, -0.05);
  EXPECT_LE(after_confirm, 0.5);
  EXPECT_NE(r["start_race_button"].get<std::string>().find("disabled"), std::string::npos) << r["start_race_button"];
  EXPECT_EQ(r["second_press"]["status"], 409) << r["second_press"];
  EXPECT_NE(r["second_press"]["error"].get<std::string>().find("raised already"), std::string::npos);
  const std::string log = read_file(mission.dir().file("out/logs/dashboard.log"));
  EXPECT_EQ(log.find("raise START_RACE"), log.rfind("raise START_RACE")) << "START_RACE went out twice:\n" << log;
  // 3. The alarm lands drone2 (the page saw it land; the report has the director's alarm).
  EXPECT_EQ(r["alarm_drone_state"].get<std::string>().rfind("landed", 0), 0U) << r["alarm_drone_state"];
  EXPECT_NE(report_contingency(report, "drone2", "ground-alarm"), nullptr) << report["contingencies"].dump(1);
  EXPECT_NE(r["alarms_shown"].get<std::string>().find("drone2"), std::string::npos) << r["alarms_shown"];
  EXPECT_TRUE(report["drones"][1]["landed"].get<bool>()) << report["drones"][1];
  EXPECT_NE(log.find("raise START_RACE"), std::string::npos);
}

}  // namespace
}  // namespace cf::test
