// Collision avoidance across processes: each scenario flies with every drone's avoidance component on a
// lossy, late telemetry link (5 % lost, 100 ms delay), and again with avoidance disabled to show the
// scenario is a real conflict. Separation is measured on the simulator's ground truth.
#include <gtest/gtest.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

struct Scenario {
  const char* name;
  const char* mission;
  // Mission clock rate: eight drones (nine processes, every drone's telemetry crossing to every other
  // drone's process) take 0.9 cores at 4x, so they fly at 4x; the smaller scenes at 8x.
  const char* speed;
  std::size_t drones;
};
// gtest prints the parameter in test names and messages: the scenario's name, not its bytes.
void PrintTo(const Scenario& s, std::ostream* os) {
  *os << s.name;
}

class AvoidanceScenario : public ::testing::TestWithParam<Scenario> {
 protected:
  static json fly(const Scenario& s, bool avoid, const TempDir& dir) {
    const auto r =
        run_process({bin("cinefleet"), "run",
                     "--no-record",    source(std::string("tests/missions/avoidance/") + s.mission),
                     "--layout",       "per-drone",
                     "--speed",        s.speed,
                     "--domain",       std::to_string(unique_domain_id()),
                     "--out",          dir.path(),
                     "--timeout",      "200",
                     "--set",          "ual.sim_radio.loss=0.05",
                     "--set",          "ual.sim_radio.delay=0.1",
                     "--set",          std::string("collision_avoidance.enabled=") + (avoid ? "true" : "false")},
                    std::chrono::seconds(150));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    json report = json::parse(read_file(dir.file("report.json")));
    std::cout << s.name << (avoid ? " with" : " without") << " avoidance: min separation " << report["min_separation_m"]
              << " m at t=" << report["min_separation_time_s"] << ", " << report["conflicts"].size()
              << " conflict records, shot start skew " << report["event_start_skew_ms"] << " ms\n";
    return report;
  }
};

TEST_P(AvoidanceScenario, KeepsTheMinimumSeparationOnALossyLateLink) {
  // Arrange
  const Scenario s = GetParam();
  TempDir dir;
  // Act
  const json report = fly(s, true, dir);
  // Assert: every shot flown, nobody closer than 3 m at any instant, and the conflicts on record.
  EXPECT_TRUE(report["completed"].get<bool>()) << report["message"];
  for (const auto& shot : report["shots"]) EXPECT_EQ(shot["status"], "done") << shot["id"];
  ASSERT_TRUE(report["min_separation_m"].is_number());
  EXPECT_GE(report["min_separation_m"].get<double>(), 3.0) << "at t=" << report["min_separation_time_s"];
  const auto& conflicts = report["conflicts"];
  ASSERT_FALSE(conflicts.empty());
  std::set<std::string> involved;
  for (const auto& c : conflicts) {
    EXPECT_TRUE(c["avoided"].get<bool>());
    EXPECT_LE(c["start"].get<double>(), c["end"].get<double>());
    if (c.contains("min_distance_m")) {
      EXPECT_GE(c["min_distance_m"].get<double>(), 3.0);
    }
    involved.insert(c["drones"][0].get<std::string>());
    involved.insert(c["drones"][1].get<std::string>());
  }
  EXPECT_EQ(involved.size(), s.drones) << conflicts.dump();
}

TEST_P(AvoidanceScenario, WithoutAvoidanceTheDronesComeCloserThanTheMinimum) {
  const Scenario s = GetParam();
  TempDir dir;
  const json report = fly(s, false, dir);
  ASSERT_TRUE(report["min_separation_m"].is_number());
  EXPECT_LT(report["min_separation_m"].get<double>(), 3.0)
      << "at t=" << report["min_separation_time_s"] << "; shot starts skewed by " << report["event_start_skew_ms"];
  // The conflicts are still predicted and logged, as not avoided.
  ASSERT_FALSE(report["conflicts"].empty());
  EXPECT_FALSE(report["conflicts"][0]["avoided"].get<bool>());
}

INSTANTIATE_TEST_SUITE_P(Scenarios, AvoidanceScenario,
                         ::testing::Values(Scenario{"HeadOn", "head_on.yaml", "8", 2},
                                           Scenario{"FourCornersSwap", "four_corners.yaml", "8", 4},
                                           Scenario{"EightConverging", "eight_converging.yaml", "4", 8},
                                           Scenario{"CrossingRails", "crossing_rails.yaml", "8", 2}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

}  // namespace
}  // namespace cf::test
