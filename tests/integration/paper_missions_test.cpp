#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cf/test/support.hpp"

namespace cf::test {
namespace {

// When the true track of a target first comes within `radius` (horizontally) of a point, from the
// simulator's truth_targets.csv (t,target,x,y,...); -1 if never.
double truth_reaches(const std::string& csv, const std::string& target, double px, double py, double radius) {
  for (const auto& r : truth_rows(csv)) {
    if (r.id == target && std::hypot(r.x - px, r.y - py) <= radius) return r.t;
  }
  return -1.0;
}

// The paper's three missions (section V.B) fly to completion with every shot done. Parkour and rowing
// fly as a preview does (one process, 8x); regatta films with vision, whose camera images are rendered
// and searched at the mission's rate (per-drone, 4x: 1.5 cores).
class PaperMission : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperMission, CompletesWithEveryShotDone) {
  TempDir dir;
  const bool vision = GetParam() == "regatta";
  const auto r = run_process({bin("cinefleet"), "run", "--no-record", source("missions/" + GetParam() + ".yaml"),
                              "--layout", vision ? "per-drone" : "single", "--speed", vision ? "4" : "8", "--domain",
                              std::to_string(unique_domain_id()), "--out", dir.path(), "--timeout", "300"},
                             std::chrono::seconds(180));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(read_file(dir.file("report.json")));
  EXPECT_TRUE(report["completed"].get<bool>());
  for (const auto& s : report["shots"]) {
    EXPECT_EQ(s["status"], "done") << s["id"];
    EXPECT_LT(s["position_error_rms_settled_m"].get<double>(), 2.0) << s["id"];
  }
  if (GetParam() == "regatta") {
    // The leaders are seen by GPS and camera: vision keeps them in the middle of the frame (the bar:
    // the central third in >= 95 % of the frames, from ground truth). Pointing RMS measured 0.53 deg on
    // an idle machine against 1.42 deg on GPS alone, but 1.15-1.85 deg with two missions and a build
    // sharing the 2 cores, so it is not asserted here.
    const auto& shots = report["shots"];
    const auto flyby = std::find_if(shots.begin(), shots.end(), [](const auto& s) { return s["id"] == "boats-flyby"; });
    ASSERT_NE(flyby, shots.end());
    EXPECT_GE((*flyby)["st_in_central_third"].get<double>(), 0.95);
  }
  if (GetParam() == "rowing") {
    // FINISH_LINE is `auto`: the event detector raised it from the boat's estimate, at the time the boat
    // truly reached the line (within 0.5 s: the estimate's along-track error at 3 m/s), and the
    // finish-line shot started on it.
    const auto& events = report["events"];
    const auto finish =
        std::find_if(events.begin(), events.end(), [](const auto& e) { return e["id"] == "FINISH_LINE"; });
    ASSERT_NE(finish, events.end());
    EXPECT_EQ((*finish)["source"], "auto");
    const double reached = truth_reaches(read_file(dir.file("truth_targets.csv")), "boat1", 180, 0, 5);
    ASSERT_GT(reached, 0.0);
    EXPECT_NEAR((*finish)["time"].get<double>(), reached, 0.5);
    const auto& shots = report["shots"];
    const auto shot = std::find_if(shots.begin(), shots.end(), [](const auto& s) { return s["id"] == "finish-line"; });
    ASSERT_NE(shot, shots.end());
    EXPECT_NEAR((*shot)["start"].get<double>(), (*finish)["time"].get<double>(), 0.2);
  }
}

INSTANTIATE_TEST_SUITE_P(Missions, PaperMission, ::testing::Values("parkour", "rowing", "regatta"),
                         [](const auto& param_info) { return std::string(param_info.param); });

}  // namespace
}  // namespace cf::test

namespace cf::test {
namespace {

// Every shot type flown by the real components (one process: the shots, not the processes, are
// under test), noise-free, measured on ground truth, and a real ST filmed through noisy GPS. One mission
// run, one test (ctest runs each test in its own process).
class EveryShotType : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const auto r = fly_in_one_process_at_4x("tests/missions/every_shot_type.yaml", *dir_);
    exit_code_ = r.exit_code;
    output_ = r.output;
    if (r.exit_code == 0) report_ = nlohmann::json::parse(r.report_json);
  }
  static void TearDownTestSuite() { delete dir_; }
  static inline TempDir* dir_ = nullptr;
  static inline int exit_code_ = -1;
  static inline std::string output_;
  static inline nlohmann::json report_;
};

TEST_F(EveryShotType, EveryShotIsDoneOnItsIdealReferenceFromItsStart) {
  // The bar, after the 2 s settling time: position RMS < 0.3 m, pointing RMS < 1 deg (static and
  // virtual STs). Chained shots fly a run-up, so they are on their moving reference from their start.
  // And the go-to before each shot turns the camera to the shot's first framing, also after the
  // elevator's straight-down view (the gimbal's lock point): no shot begins looking elsewhere (a camera
  // left locked near the nadir used to start the orbit 68 deg off).
  // A miss names the components whose control ticks came late, if any did (a starved machine).
  ASSERT_EQ(exit_code_, 0) << output_;
  ASSERT_EQ(report_["shots"].size(), 10u);
  const std::string late = log_lines_with(dir_->file("logs"), "more than a period late");
  int rail_shots = 0;
  for (const auto& s : report_["shots"]) {
    const std::string id = s["id"];
    EXPECT_EQ(s["status"], "done") << id;
    if (id == "real-st") continue;
    ++rail_shots;
    const std::string why = id + "\n" + late;
    EXPECT_LT(s["position_error_rms_settled_m"].get<double>(), 0.3) << why;
    EXPECT_LT(s["pointing_error_rms_settled_deg"].get<double>(), 1.0) << why;
    EXPECT_LT(s["pointing_error_max_deg"].get<double>(), 5.0) << why;
  }
  EXPECT_EQ(rail_shots, 9);
  // A real ST 40 m away, its GPS device at sigma 1.5 m, 10 Hz, 100 ms late: pointing (against the
  // target's true position) RMS < 3 deg.
  const auto& shots = report_["shots"];
  const auto it = std::find_if(shots.begin(), shots.end(), [](const auto& s) { return s["id"] == "real-st"; });
  ASSERT_NE(it, shots.end());
  EXPECT_EQ((*it)["status"], "done");
  EXPECT_LT((*it)["pointing_error_rms_settled_deg"].get<double>(), 3.0);
}

}  // namespace
}  // namespace cf::test

namespace cf::test {
namespace {

// Missions of the original system, run from their XML as the dashboard wrote them (imported on
// the fly; the converted mission is kept beside the report), fly to completion in the simulator.
class OriginalMission : public ::testing::TestWithParam<std::string> {};

TEST_P(OriginalMission, RunsFromItsXmlToCompletion) {
  TempDir dir;
  std::string xml;
  for (const auto& e : std::filesystem::directory_iterator(source("tests/fixtures/multidrone/missions"))) {
    if (e.path().filename().string().rfind(GetParam() + "_", 0) == 0) xml = e.path().string();
  }
  ASSERT_FALSE(xml.empty()) << GetParam();
  // 05 tracks its target visually (camera images rendered and searched: 1.7 cores at 8x); the others at 12x.
  const auto r = run_process(
      {bin("cinefleet"), "run", "--no-record", xml, "--layout", "per-drone", "--speed", GetParam() == "05" ? "8" : "12",
       "--domain", std::to_string(unique_domain_id()), "--out", dir.path(), "--timeout", "400"},
      std::chrono::seconds(150));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("mission.yaml")));
  const auto report = nlohmann::json::parse(read_file(dir.file("report.json")));
  EXPECT_TRUE(report["completed"].get<bool>());
  ASSERT_FALSE(report["shots"].empty());
  for (const auto& s : report["shots"]) EXPECT_EQ(s["status"], "done") << s["id"];
  for (const auto& d : report["drones"]) {
    if (d["distance_m"].get<double>() > 0) {
      EXPECT_TRUE(d["landed"].get<bool>()) << d["id"];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Xml, OriginalMission, ::testing::Values("01", "05", "06", "09", "12"),
                         [](const auto& param_info) { return "mission" + std::string(param_info.param); });

}  // namespace
}  // namespace cf::test
