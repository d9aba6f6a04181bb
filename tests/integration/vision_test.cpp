#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cf/test/support.hpp"

namespace cf::test {
namespace {

// Vision against GPS on the same run. Two drones film one cyclist with the same lateral shot
// from either side of the road; drone2 is told to point by GPS only. The cyclist is hidden from the
// cameras 15..17 s after the start. One mission run, one test (ctest runs each test in its own process).
class VisionAgainstGps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const auto r =
        run_process({bin("cinefleet"), "run", "--no-record", source("tests/missions/vision_vs_gps.yaml"), "--layout",
                     "per-drone", "--speed", "2", "--domain", std::to_string(unique_domain_id()), "--out", dir_->path(),
                     "--timeout", "200", "--set", "drone2:shot_executor.vision.enabled=false"},
                    std::chrono::seconds(180));
    exit_code_ = r.exit_code;
    output_ = r.output;
    if (r.exit_code == 0) report_ = nlohmann::json::parse(read_file(dir_->file("report.json")));
  }
  static void TearDownTestSuite() { delete dir_; }

  static const nlohmann::json& shot(const std::string& id) {
    const auto& shots = report_["shots"];
    const auto it = std::find_if(shots.begin(), shots.end(), [&](const auto& s) { return s["id"] == id; });
    static const nlohmann::json none;
    return it == shots.end() ? none : *it;
  }
  // RMS of the report's per-second pointing errors over seconds [from, to) of a shot.
  static double rms_between(const nlohmann::json& s, std::size_t from, std::size_t to) {
    const auto by_second = s["pointing_error_by_second_deg"].get<std::vector<double>>();
    double sq = 0;
    std::size_t n = 0;
    for (std::size_t k = from; k < to && k < by_second.size(); ++k, ++n) sq += by_second[k] * by_second[k];
    return n > 0 ? std::sqrt(sq / static_cast<double>(n)) : -1.0;
  }

  static inline TempDir* dir_ = nullptr;
  static inline int exit_code_ = -1;
  static inline std::string output_;
  static inline nlohmann::json report_;
};

TEST_F(VisionAgainstGps, KeepsTheTargetCentredBeatsGpsAndRecoversAfterItWasHidden) {
  ASSERT_EQ(exit_code_, 0) << output_;
  const auto& vision = shot("vision-side");
  const auto& gps = shot("gps-side");
  ASSERT_EQ(vision["status"], "done");
  ASSERT_EQ(gps["status"], "done");
  // Both drones see the same GPS fixes. Measured on an idle machine: vision 0.37 deg RMS, GPS only 1.62.
  std::cout << "pointing RMS after settling: vision " << vision["pointing_error_rms_settled_deg"] << " deg, GPS only "
            << gps["pointing_error_rms_settled_deg"] << " deg; central third: vision " << vision["st_in_central_third"]
            << ", GPS only " << gps["st_in_central_third"] << "\n";
  EXPECT_GE(vision["st_in_central_third"].get<double>(), 0.95);
  EXPECT_LT(vision["pointing_error_rms_settled_deg"].get<double>(),
            0.7 * gps["pointing_error_rms_settled_deg"].get<double>());

  // Hidden for 2 s, vision takes the camera back. The executor's log says when vision lost the cyclist
  // and saw it again: within half a second of the bridge's ends (15 and 17 s after the start), as the
  // detector reports every image, blob or none. (A loaded machine may add short losses elsewhere, for
  // an image late by more than the timeout; they are allowed, not counted here.)
  const double start = vision["start"].get<double>();
  const std::string log = read_file(dir_->file("logs/shot-executor-drone1.log"));
  const std::regex note(
      "vision (does not see|sees) 'cyclist' (?:again )?at t=([0-9.]+) s( \\(no blob in the image\\))?");
  double lost = -1, back = -1;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), note); it != std::sregex_iterator(); ++it) {
    const double t = std::stod((*it)[2]) - start;
    if ((*it)[1] == "does not see" && (*it)[3].matched && std::abs(t - 15.25) <= 0.25) lost = t;
    if ((*it)[1] == "sees" && lost > 0 && back < 0) back = t;
  }
  EXPECT_NEAR(lost, 15.25, 0.25) << log;
  EXPECT_NEAR(back, 17.25, 0.25) << log;
  std::smatch share;
  ASSERT_TRUE(std::regex_search(log, share, std::regex("vision pointed the camera ([0-9]+) % of the shot"))) << log;
  EXPECT_GE(std::stoi(share[1]), 85);  // 2 s hidden of 30 s: 93 % at most
  // Pointing in the 10 s after it came back is as good as in the 10 s before it was hidden.
  const double before = rms_between(vision, 5, 15);
  const double after = rms_between(vision, 18, 28);
  EXPECT_LT(after, 1.0);
  EXPECT_LT(after, 2.0 * before + 0.2);
  EXPECT_LT(after, rms_between(shot("gps-side"), 18, 28));
}

}  // namespace
}  // namespace cf::test
