// A real scene, tests/missions/bends.yaml: four drones, every shot type, one GPS-tracked cyclist
// (sigma 1 m, 4 m/s) on a road that bends by 45 degrees twice, seven sequences on START_RACE chained and
// delayed over 90 s, drones waiting and in transit near the others' shots. Planned, then flown at 4x.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "cf/test/support.hpp"

namespace cf::test {
namespace {

class BendsScene : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const auto plan =
        run_process({bin("cinefleet"), "plan", source("tests/missions/bends.yaml")}, std::chrono::seconds(60));
    plan_exit_ = plan.exit_code;
    plan_output_ = plan.output;
    // The scene's drones fly at up to 10 m/s (the mission's max_speed); so may their shots.
    const auto r =
        fly_in_one_process_at_4x("tests/missions/bends.yaml", *dir_, {"--set", "shot_executor.tracking.max_speed=10"});
    exit_code_ = r.exit_code;
    output_ = r.output;
    if (r.exit_code == 0) report_ = nlohmann::json::parse(r.report_json);
  }
  static void TearDownTestSuite() { delete dir_; }
  static inline TempDir* dir_ = nullptr;
  static inline int plan_exit_ = -1, exit_code_ = -1;
  static inline std::string plan_output_, output_;
  static inline nlohmann::json report_;
};

// The bars, after the 2 s settling time: position RMS < 0.3 m on a rail (virtual-traj) and
// < 0.5 m following the cyclist (virtual-path, actual-target); pointing RMS < 1 deg at a virtual ST (or
// none) and < 3 deg at the cyclist; the cyclist in the central third >= 90 % of each shot that films it;
// every drone's direction of travel within 45 deg of its reference's (no loop); none beyond its 10 m/s.
// Measured: 0.01-0.12 m on the rails, 0.14-0.27 m following the cyclist, pointing 0.2-0.7 deg.
void expect_every_shot_on_its_reference(const nlohmann::json& shots) {
  for (const auto& s : shots) {
    const std::string id = s["id"];
    const std::string why = id + ": " + s.dump().substr(0, 600);
    const bool on_rail = id == "overview" || id == "rise" || id == "over-road" || id == "rail-side";
    EXPECT_LT(s["position_error_rms_settled_m"].get<double>(), on_rail ? 0.3 : 0.5) << why;
    EXPECT_LT(s["pointing_error_rms_settled_deg"].get<double>(), on_rail ? 1.0 : 3.0) << why;
    EXPECT_LT(s["travel_direction_error_max_deg"].get<double>(), 45.0) << why;
    if (!on_rail) {
      EXPECT_GE(s["st_in_central_third"].get<double>(), 0.9) << why;
    }
    EXPECT_LE(s["max_speed_m_s"].get<double>(), 10.0 + 0.2) << why;
  }
}

// A drone waiting at a start, in transit or idle gives way to one that is shooting: a shot loses time to
// avoidance only when the other drone is shooting too (then no more than 0.5 s of it is lost to a
// drone that was not shooting at the time).
void expect_no_shot_time_lost_to_a_drone_not_shooting(const nlohmann::json& shots, const nlohmann::json& conflicts) {
  auto shooting = [&](const std::string& drone, double from, double to) {
    double overlap = 0.0;
    for (const auto& s : shots) {
      if (s["drone"] != drone) continue;
      overlap += std::max(0.0, std::min(to, s["end"].get<double>()) - std::max(from, s["start"].get<double>()));
    }
    return overlap;
  };
  for (const auto& c : conflicts) {
    const std::string a = c["drones"][0], b = c["drones"][1];
    for (const auto& [drone, other] : {std::pair{a, b}, std::pair{b, a}}) {
      const double lost = c["shot_time_lost_s"].value(drone, 0.0);
      if (lost <= 0.0) continue;
      const double while_other_shot = shooting(other, c["start"].get<double>(), c["end"].get<double>() + 1.0);
      EXPECT_LE(lost - while_other_shot, 0.5) << drone << " lost " << lost << " s to " << other << ": " << c.dump();
    }
  }
}

// Every conflict flown in which the drones came within the plan's course separation (planner.
// conflict_course_separation, 10 m) was one the plan foresaw. Avoidance also engages on the 6 s straight
// courses of two slow drones further apart (one braking at the end of its shot 15 m from one settling at
// its start): there a velocity off by less than 1 m/s moves the course's closest by metres, which no plan
// foresees; such an engagement must cost no shot time (above) and is counted in the report all the same.
void expect_every_close_conflict_foreseen(const nlohmann::json& conflicts) {
  constexpr double kCourseSeparation = 10.0;
  for (const auto& c : conflicts) {
    if (c.value("predicted", false)) continue;
    EXPECT_GE(c.value("min_distance_m", 0.0), kCourseSeparation) << c.dump();
  }
}

TEST_F(BendsScene, IsPlannedAndFlownWithEveryShotOnItsReferenceAndNoneGivingWayToADroneNotShooting) {
  // Arrange: the plan and the flight (SetUpTestSuite).
  // Assert
  ASSERT_EQ(plan_exit_, 0) << plan_output_;
  ASSERT_EQ(exit_code_, 0) << output_;
  ASSERT_EQ(report_["shots"].size(), 10u);
  for (const auto& s : report_["shots"]) EXPECT_EQ(s["status"], "done") << s["id"];
  expect_every_shot_on_its_reference(report_["shots"]);
  expect_no_shot_time_lost_to_a_drone_not_shooting(report_["shots"], report_["conflicts"]);
  expect_every_close_conflict_foreseen(report_["conflicts"]);
}

}  // namespace
}  // namespace cf::test
