#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

// ground + simulator + two drone stacks (ual, shot executor, scheduler) as separate processes.
TEST(RunMission, TwoDronesStartTheirEventShotsTogetherFlyThemAccuratelyAndLand) {
  // Arrange
  TempDir dir;
  const int domain = unique_domain_id();
  // Act
  const auto r =
      run_process({bin("cinefleet"), "run", "--no-record", source("tests/missions/two_drones_one_event.yaml"),
                   "--speed", "4", "--domain", std::to_string(domain), "--out", dir.path(), "--timeout", "150"},
                  std::chrono::seconds(120));
  // Assert
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json report = json::parse(read_file(dir.file("report.json")));
  EXPECT_TRUE(report["completed"].get<bool>());
  const json* hover = report_shot(report, "hover");
  const json* track = report_shot(report, "track");
  ASSERT_TRUE(hover && track);
  EXPECT_EQ((*hover)["status"], "done");
  EXPECT_EQ((*track)["status"], "done");
  EXPECT_NE((*hover)["drone"], (*track)["drone"]);
  // Started together: at event time + 0.5 s, within 50 ms of each other.
  const double start_gap = std::abs((*hover)["start"].get<double>() - (*track)["start"].get<double>());
  EXPECT_LT(start_gap, 0.050);
  EXPECT_LT(report["event_start_skew_ms"]["GO"].get<double>(), 50.0);
  EXPECT_NEAR((*hover)["start"].get<double>(), report["events"][0]["time"].get<double>() + 0.5, 0.05);
  // Noise-free static and lateral: position error RMS below 0.3 m after the first 2 s.
  EXPECT_LT((*hover)["position_error_rms_settled_m"].get<double>(), 0.3);
  EXPECT_LT((*track)["position_error_rms_settled_m"].get<double>(), 0.3);
  EXPECT_LT((*hover)["pointing_error_rms_settled_deg"].get<double>(), 1.0);
  EXPECT_LT((*track)["pointing_error_rms_settled_deg"].get<double>(), 1.0);
  for (const auto& d : report["drones"]) {
    EXPECT_TRUE(d["landed"].get<bool>()) << d["id"];
    EXPECT_GT(d["distance_m"].get<double>(), 20.0);
  }
  // At --speed 4 the mission takes about a quarter of its mission time on the wall clock.
  const double ratio = report["mission_duration_s"].get<double>() / report["wall_duration_s"].get<double>();
  EXPECT_NEAR(ratio, 4.0, 0.6);
  EXPECT_TRUE(std::filesystem::file_size(dir.file("report.png")) > 10000);
}

TEST(RunMission, InvalidMissionStartsNothing) {
  TempDir dir;
  const auto r =
      run_process({bin("cinefleet"), "run", "--no-record", source("tests/fixtures/invalid/unknown_event.yaml"), "--out",
                   dir.file("run"), "--domain", std::to_string(unique_domain_id())},
                  std::chrono::seconds(30));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("shots[0].start.event: unknown event 'GOO'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing was started"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir.file("run")));  // no process ever wrote anything
}

TEST(RunMission, ASettingNoComponentReadsOrForAnUnknownDroneStartsNothing) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"shot_exector.vision.enabled=false",
       "--set shot_exector.vision.enabled=false: no component reads the section "
       "'shot_exector'"},
      {"drone9:shot_executor.vision.enabled=false", "the mission has no drone 'drone9'"},
      {"drone1:planner.run_up=2", "the mission-controller is not a drone's component: drop 'drone1:'"},
      {"shot_executor.vision.enabled", "expected [DRONE:]KEY=VALUE"},
  };
  for (const auto& [setting, message] : cases) {
    TempDir dir;
    const auto r =
        run_process({bin("cinefleet"), "run", "--no-record", source("tests/missions/vision_vs_gps.yaml"), "--out",
                     dir.file("run"), "--domain", std::to_string(unique_domain_id()), "--set", setting},
                    std::chrono::seconds(30));
    EXPECT_EQ(r.exit_code, 1) << setting;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("run"))) << setting;
  }
}

TEST(RunMission, MissionThePlannerCannotCoverMovesNoDrone) {
  TempDir dir;
  // Three concurrent shots for two drones.
  std::string text = read_file(source("tests/missions/two_drones_one_event.yaml"));
  text += R"(  - id: third
    type: lateral
    start: {event: GO}
    duration: 10
    rt: {mode: virtual-traj, path: [{x: -10, y: 5}, {x: 30, y: 5}], speed: 2.5}
    st: {type: virtual}
    params: {y_0: 8, z_0: 3}
)";
  write_file(dir.file("three.yaml"), text);
  const auto r = run_process({bin("cinefleet"), "run", "--no-record", dir.file("three.yaml"), "--speed", "4", "--out",
                              dir.file("run"), "--domain", std::to_string(unique_domain_id())},
                             std::chrono::seconds(60));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("3 shot sequences on GO fly at once at t~"), std::string::npos) << r.output;
  // Ground truth shows both drones never left the ground.
  const std::string truth = read_file(dir.file("run/truth_drones.csv"));
  EXPECT_EQ(truth.find("taking-off"), std::string::npos);
  EXPECT_EQ(truth.find("flying-auto"), std::string::npos);
}

}  // namespace
}  // namespace cf::test

namespace cf::test {
namespace {

// The go-to crosses a no-fly zone in a straight line; flown, no ground-truth sample of the drone
// is inside the zone (nor within 2 m of it), and the shot is done on time.
TEST(RunMission, TheDroneFliesAroundTheNoFlyZone) {
  TempDir dir;
  const auto r =
      run_process({bin("cinefleet"), "run", "--no-record", source("tests/missions/no_fly_detour.yaml"), "--layout",
                   "per-drone", "--speed", "8", "--domain", std::to_string(unique_domain_id()), "--out", dir.path()},
                  std::chrono::seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int samples = 0, beside = 0;
  double closest = 1e9;
  for (const auto& row : drone_truth_rows(dir.path())) {
    const double px = row.x, py = row.y;
    const double dx = std::max({-15.0 - px, 0.0, px - 15.0}), dy = std::max({-20.0 - py, 0.0, py - 20.0});
    closest = std::min(closest, std::hypot(dx, dy));
    ++samples;
    if (px > -15 && px < 15) ++beside;  // passing the zone's side
  }
  std::cout << "closest approach to the zone: " << closest << " m\n";
  EXPECT_GT(samples, 1000);
  EXPECT_GT(beside, 50);    // it did pass the zone (there and back)
  EXPECT_GE(closest, 2.0);  // the plan keeps 3 m; the flight stays outside with room to spare
  const auto report = nlohmann::json::parse(read_file(dir.file("report.json")));
  EXPECT_EQ(report["shots"][0]["status"], "done");
  EXPECT_LT(report["shots"][0]["lateness_s"].get<double>(), 0.5);
}

}  // namespace
}  // namespace cf::test
