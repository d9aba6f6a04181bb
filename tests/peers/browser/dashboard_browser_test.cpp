// The end-to-end browser test: Debian's headless Chromium driven by Debian's python3-selenium
// (tests/peers/browser/dashboard_e2e.py) on the dashboard of a live missions/demo.yaml run with
// --manual-events. The page draws both drones where their fleet state put them, within 1 s; START_RACE
// pressed on the page starts the shots (the report's START_RACE within 0.5 s of the click); the alarm
// button lands the drone it names; a drone's camera is shown; drone1's gimbal taken by hand turns the
// simulated camera as the stick asks, the report marks the span, and the shot points it again after; a
// shot taken out is re-planned away; in the Design mode a mission's errors show with their lines, an
// edit lands in its text, and its preview (parkour, flown at preview speed) plays to the end. Screenshots are kept in
// the test's output folder (CF_KEEP_TEST_DIRS) and their paths printed. Skipped, saying why, where Chromium or its
// driver is missing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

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

// An XYZ tile folder covering `radius` m about (lat, lon) at zooms 15 to 19, each tile a copy of `image`;
// how many tiles it holds.
int write_tiles(const std::string& dir, double lat, double lon, double radius, const std::string& image) {
  int n = 0;
  const double dlat = radius / 111320.0, dlon = radius / (111320.0 * std::cos(lat * M_PI / 180.0));
  for (int z = 15; z <= 19; ++z) {
    const double tiles = std::pow(2.0, z);
    const auto column = [&](double lo) { return static_cast<int>((lo + 180.0) / 360.0 * tiles); };
    const auto row = [&](double la) {
      const double r = la * M_PI / 180.0;
      return static_cast<int>((1.0 - std::log(std::tan(r) + 1.0 / std::cos(r)) / M_PI) / 2.0 * tiles);
    };
    for (int x = column(lon - dlon); x <= column(lon + dlon); ++x) {
      for (int y = row(lat + dlat); y <= row(lat - dlat); ++y) {
        const std::string folder = dir + "/" + std::to_string(z) + "/" + std::to_string(x);
        std::filesystem::create_directories(folder);
        std::filesystem::copy_file(image, folder + "/" + std::to_string(y) + ".png",
                                   std::filesystem::copy_options::overwrite_existing);
        ++n;
      }
    }
  }
  return n;
}

TEST(DashboardBrowser, ThePageShowsTheDronesRaisesTheEventAndLandsTheDroneItsAlarmNames) {
  for (const char* needed : {"/usr/bin/chromium", "/usr/bin/chromedriver"})
    if (!std::filesystem::exists(needed))
      GTEST_SKIP() << needed << " is not installed (apt-get install chromium chromium-driver)";
  // Arrange: the run, its dashboard on a port of this test's own; fleet states echoed meanwhile.
  const std::string port = std::to_string(18000 + unique_domain_id());
  BackgroundMission mission(source("missions/demo.yaml"), {"--speed", "2", "--manual-events", "--dashboard=" + port},
                            std::chrono::seconds(200), BackgroundMission::Recorded::Yes);
  ASSERT_TRUE(reach_mission_time(mission.domain(), 2.0));
  const TempDir shots;
  const int echo = start_process({bin("cinefleet"), "echo", "cinefleet/fleet_state", "--seconds", "40", "--domain",
                                  std::to_string(mission.domain())},
                                 shots.file("fleet_state.jsonl"));
  // Act
  const auto page = run_process({"/usr/bin/python3", source("tests/peers/browser/dashboard_e2e.py"), "live",
                                 "http://127.0.0.1:" + port + "/", shots.path(), "drone2"},
                                std::chrono::seconds(180));
  stop_process(echo);
  const auto& flown = mission.finish();
  ASSERT_EQ(page.exit_code, 0) << page.output;
  const json r = json::parse(last_json_line(page.output));
  if (r.contains("skipped")) GTEST_SKIP() << r["skipped"].get<std::string>();
  // ... and once the run has ended, a dashboard of its own (`cinefleet dashboard`) on its folder: the
  // run's recording replayed; a mission designed, edited and previewed.
  // Over map tiles from a folder (a Leaflet image stands for each one) around the missions' origins.
  const std::string tiles = shots.file("tiles");
  const std::string tile_image = "/usr/share/javascript/leaflet/images/layers.png";
  const int tile_files = write_tiles(tiles, 54.1717, 10.1322, 400.0, tile_image) +  // demo's field
                         write_tiles(tiles, 54.2026, 10.1205, 400.0, tile_image);   // parkour's, previewed
  const std::string studio_port = std::to_string(19000 + unique_domain_id());
  const int studio =
      start_process({bin("cinefleet"), "dashboard", source("missions/demo.yaml"), "--port", studio_port, "--domain",
                     std::to_string(mission.domain()), "--recordings", mission.dir().file("out"), "--set",
                     "dashboard.studio_dir=" + shots.path(), "--set", "dashboard.tiles=" + tiles},
                    shots.file("studio-dashboard.log"));
  for (int i = 0; i < 100 && read_file(shots.file("studio-dashboard.log")).find("dashboard: http") == std::string::npos;
       ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto studio_page =
      run_process({"/usr/bin/python3", source("tests/peers/browser/dashboard_e2e.py"), "studio",
                   "http://127.0.0.1:" + studio_port + "/", shots.path(), source("missions/parkour.yaml")},
                  std::chrono::seconds(300));
  stop_process(studio);
  // Assert
  ASSERT_EQ(studio_page.exit_code, 0) << studio_page.output;
  const json st = json::parse(last_json_line(studio_page.output));
  EXPECT_TRUE(st["errors"].empty()) << st["errors"] << read_file(shots.file("studio-dashboard.log"));
  EXPECT_TRUE(st.value("browser_log", json::array()).empty()) << st["browser_log"];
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
  // 3. drone1's gimbal by hand: still while held without a stick, then 0.6 rad/s to the left (heading,
  // clockwise from north, falls) for as long as the key was down, the report's span from the take to the
  // hand-back, and the shot pointing the camera again after it (its settled error small again).
  const json& g = r["gimbal"];
  const auto heading = [](const json& sample) { return sample["heading_deg"].get<double>(); };
  const auto turned = [&](const json& a, const json& b) { return std::remainder(heading(b) - heading(a), 360.0); };
  const double held_for = g["key_up_at"].get<double>() - g["key_down_at"].get<double>();  // mission s
  const double wanted = -0.6 * held_for * 180.0 / M_PI;                                   // degrees
  std::cout << "gimbal by hand: turned " << turned(g["held_still"], g["panned"]) << " deg (wanted " << wanted
            << "), zoom " << g["zoom"] << "; " << g["shown"] << " | after: " << g["shown_after"] << "\n";
  EXPECT_NEAR(turned(g["held_still"], g["panned"]), wanted, 0.3 * std::abs(wanted)) << g.dump();
  EXPECT_DOUBLE_EQ(g["zoom"].get<double>(), 2.0);
  EXPECT_NE(g["shown"].get<std::string>().find("by hand: 127.0.0.1 page"), std::string::npos) << g["shown"];
  EXPECT_NE(g["held_row"].get<std::string>().find("by-hand"), std::string::npos) << g["held_row"];
  EXPECT_NE(g["shown_after"].get<std::string>().find("the shot points it"), std::string::npos) << g["shown_after"];
  ASSERT_EQ(report["gimbal_by_hand"].size(), 1U) << report["gimbal_by_hand"];
  const json& span = report["gimbal_by_hand"][0];
  EXPECT_EQ(span["drone"], "drone1");
  EXPECT_TRUE(span["handed_back"].get<bool>()) << span;
  EXPECT_NEAR(span["start"].get<double>(), g["taken_at"].get<double>(), 0.5) << span;
  EXPECT_NEAR(span["end"].get<double>(), g["handed_back_at"].get<double>(), 0.5) << span;
  const json* held_shot = nullptr;
  for (const auto& shot : report["shots"])
    if (shot["drone"] == "drone1" && shot.contains("gimbal_by_hand")) held_shot = &shot;
  ASSERT_NE(held_shot, nullptr) << report["shots"].dump(1);
  EXPECT_GT((*held_shot)["pointing_by_hand_samples"].get<int>(), 0) << held_shot->dump();
  const auto& by_second = (*held_shot)["pointing_error_by_second_deg"];
  const double resettled = span["end"].get<double>() + 2.0 - (*held_shot)["start"].get<double>();
  double worst_after = 0.0;
  for (std::size_t k = static_cast<std::size_t>(std::ceil(resettled)); k + 1 < by_second.size(); ++k)
    worst_after = std::max(worst_after, by_second[k].get<double>());
  std::cout << (*held_shot)["id"] << ": pointing error after the hand-back (and 2 s) at most " << worst_after
            << " deg\n";
  EXPECT_LT(worst_after, 3.0) << held_shot->dump();
  const std::string executor = read_file(mission.dir().file("out/logs/shot-executor-drone1.log"));
  EXPECT_NE(executor.find("gimbal and lens by hand (dashboard 127.0.0.1 page"), std::string::npos) << executor;
  EXPECT_NE(executor.find("handed back by dashboard 127.0.0.1 page"), std::string::npos) << executor;
  // 4. finish-side taken out from the page: the controller re-planned what is left without it, and the
  // report says who took it out and that it is no failure of the mission's.
  EXPECT_NE(r["take_out_row"].get<std::string>().find("taken out"), std::string::npos) << r["take_out_row"];
  const json* finish = report_shot(report, "finish-side");
  ASSERT_NE(finish, nullptr);
  EXPECT_EQ((*finish)["status"], "taken-out") << finish->dump();
  EXPECT_NE((*finish)["reason"].get<std::string>().find("taken out by dashboard 127.0.0.1 page"), std::string::npos)
      << finish->dump();
  bool replanned = false;
  for (const auto& c : report["contingencies"])
    replanned =
        replanned || c["message"].get<std::string>().find("the director took finish-side out") != std::string::npos;
  EXPECT_TRUE(replanned) << report["contingencies"].dump(1);
  EXPECT_NE(log.find("take shot finish-side out"), std::string::npos) << log;
  // 5. The alarm lands drone2 (the page saw it land; the report has the director's alarm).
  EXPECT_EQ(r["alarm_drone_state"].get<std::string>().rfind("landed", 0), 0U) << r["alarm_drone_state"];
  EXPECT_NE(report_contingency(report, "drone2", "ground-alarm"), nullptr) << report["contingencies"].dump(1);
  EXPECT_NE(r["alarms_shown"].get<std::string>().find("drone2"), std::string::npos) << r["alarms_shown"];
  EXPECT_NE(
      r["alarms_shown"].get<std::string>().find("mission controller: re-planned, the director took finish-side out"),
      std::string::npos)
      << r["alarms_shown"];
  EXPECT_TRUE(report["drones"][1]["landed"].get<bool>()) << report["drones"][1];
  EXPECT_NE(log.find("raise START_RACE"), std::string::npos);
  // 6. The run replayed in the page to its end: its span, its end state, START_RACE at its time, and the
  // drones where the report has them at the end.
  const json& replay = st["replay"];
  std::cout << "replay: " << replay.dump() << "\n";
  EXPECT_NEAR(replay["t"].get<double>(), replay["end"].get<double>(), 1e-6);
  EXPECT_GT(replay["end"].get<double>() - replay["start"].get<double>(), 60.0) << replay;
  EXPECT_EQ(replay["state"], report["final_state"]) << replay;
  ASSERT_EQ(replay["events"].size(), 1U) << replay;
  EXPECT_DOUBLE_EQ(replay["events"][0]["time"].get<double>(), (*start)["time"].get<double>());
  for (const auto& d : report["drones"]) {
    const auto& at_end = replay["drones"][d["id"].get<std::string>()];
    EXPECT_LT(std::hypot(at_end[0].get<double>() - d["end_position"][0].get<double>(),
                         at_end[1].get<double>() - d["end_position"][1].get<double>()),
              1.0)
        << d << " replayed at " << at_end;
  }
  EXPECT_GT(replay["alarms"].get<int>(), 0) << replay;  // drone2's alarm
  EXPECT_GT(replay["tiles_loaded"].get<int>(), 0) << replay << " of " << tile_files << " tiles in " << tiles;
  EXPECT_EQ(replay["tiles_failed"].get<int>(), 0) << replay;
  // 7. Design: the broken mission's error with its line; parkour's plan; the edits in its text (the
  // rest of the file as it was); the preview flown and played to its end, the delay edited in it.
  EXPECT_NE(st["broken"].get<std::string>().find("line 24: shots[0].duration: must be within"), std::string::npos)
      << st["broken"];
  EXPECT_EQ(st["design_shot_drone"].size(), 5U) << st["design_shot_drone"];
  EXPECT_NE(st["design_plan"].get<std::string>().find("approach → drone"), std::string::npos) << st["design_plan"];
  const std::string edited = st["edited_text"];
  const std::string original = read_file(source("missions/parkour.yaml"));
  EXPECT_TRUE(st["edited_ok"].get<bool>());
  EXPECT_NE(edited.find("start: {event: START_RACE, delay: 2}\n    duration: 15"), std::string::npos) << edited;
  EXPECT_EQ(edited.find("path: [{x: -40, y: -8}"), std::string::npos) << "the dragged rail point did not move";
  EXPECT_NE(edited.find("# The paper's parkour mission"), std::string::npos);  // the comments stay
  EXPECT_EQ(std::count(edited.begin(), edited.end(), '\n'), std::count(original.begin(), original.end(), '\n'));
  const json& preview = st["preview"];
  std::cout << "preview: " << preview.dump() << "\n";
  EXPECT_EQ(preview["final_state"], "completed") << preview;
  EXPECT_EQ(preview["state"], "completed") << preview;
  EXPECT_NEAR(preview["t"].get<double>(), preview["end"].get<double>(), 1e-6);
  for (const auto& [drone, flight] : preview["drones"].items())
    EXPECT_EQ(flight.get<std::string>().rfind("landed", 0), 0U) << drone << " " << flight;
  EXPECT_GT(preview["timeline"].get<int>(), 10) << preview;
  for (const auto& flight : st["preview_middle"]) EXPECT_EQ(flight, "flying-auto") << st["preview_middle"];
  const json preview_report = json::parse(read_file(preview["out"].get<std::string>() + "/report.json"));
  const json* overview = report_shot(preview_report, "overview");
  ASSERT_NE(overview, nullptr);
  EXPECT_NEAR((*overview)["scheduled_start"].get<double>(), 22.0, 0.1) << overview->dump();  // START_RACE 20 + 2
}

}  // namespace
}  // namespace cf::test
