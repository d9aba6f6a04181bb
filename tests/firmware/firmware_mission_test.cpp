// The real autopilot firmware flies the missions: ArduPilot Copter 4.7-dev SITL and PX4 SITL (SIH), one
// vehicle per drone homed at its start, the vehicle layer's MAVLink backend with its default settings
// (the fence required), every figure of the report measured from the vehicles' own telemetry. Skipped,
// saying why, where the firmware is not there (CF_FIRMWARE_DIR).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "cf/test/firmware.hpp"
#include "cf/test/npm_peer.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"
#include "firmware_run.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

// A mission on one firmware, its START_RACE pressed by hand at a mission time every vehicle's take-off
// is over by (PX4's takes 13 s and more). `against_simulated`: flown again on the simulated autopilots of
// that firmware, to compare (one mission per firmware does: the comparison is of the vehicles' timing and
// of the report's sources, which do not depend on the mission).
struct FirmwareCase {
  FirmwareKind kind;
  std::string mission;
  bool against_simulated = false;
  double start_race = 30.0;
};
void PrintTo(const FirmwareCase& c, std::ostream* os) {
  *os << to_string(c.kind) << " " << c.mission;
}

class FirmwareMission : public ::testing::TestWithParam<FirmwareCase> {
 protected:
  void SetUp() override {
    if (const auto why = firmware_missing(GetParam().kind); !why.empty()) GTEST_SKIP() << why;
    // The autopilot's own log is read by npm's @foxglove/ulog (PX4's) or the peer's dataflash reader.
    // Without npm the flight is still flown and checked; the test then ends skipped, saying why.
    const std::filesystem::path npm_dir = CF_NPM_PEERS_DIR;
    no_log_reader_ = install_npm_packages(npm_dir.string(), {"@foxglove/ulog@2.3.2"});
    if (!no_log_reader_.empty()) return;
    log_reader_ = (npm_dir / "gimbal_log.mjs").string();
    std::filesystem::copy_file(source("tests/peers/autopilot_log/gimbal_log.mjs"), log_reader_,
                               std::filesystem::copy_options::overwrite_existing);
  }
  TempDir dir_;
  std::string log_reader_;
  std::string no_log_reader_;  // why the autopilot's log cannot be read here
};

TEST_P(FirmwareMission, FliesEveryShotOnTwoVehiclesAtRealTimeWithinTheBars) {
  // Arrange: the mission's two drones, each on its own SITL vehicle at 1x; START_RACE raised 3 s ahead
  // of its time (its shots run up). Then, for one mission, the same on the simulated autopilots of that
  // firmware, at 4x.
  const FirmwareCase& c = GetParam();
  FirmwareFleet fleet(c.kind, source(c.mission), dir_.file("sitl"), FirmwareOptions{});
  ASSERT_EQ(fleet.wait_ready(std::chrono::seconds(120)), "");
  // Act
  const FirmwareRun run = fly_on_firmware(fleet, c.mission, dir_, {{"START_RACE", c.start_race}});
  const auto logs = fleet.stop();
  // Assert
  ASSERT_EQ(run.exit_code, 0) << run.output;
  expect_every_shot_within_the_bars(run);
  if (no_log_reader_.empty()) expect_gimbal_as_the_autopilot_logged(run, logs, log_reader_);
  expect_the_fence_accepted(run, {"drone1", "drone2"});
  if (c.against_simulated) {
    const FirmwareRun simulated =
        fly_on_simulated_autopilots(c.kind, c.mission, dir_, {{"START_RACE", c.start_race}}, 4.0);
    ASSERT_EQ(simulated.exit_code, 0) << simulated.output;
    expect_durations_alike(run, simulated);
    expect_telemetry_report_as_truth(simulated);
  }
  if (!no_log_reader_.empty()) GTEST_SKIP() << "the autopilot's own log not read: " << no_log_reader_;
}

INSTANTIATE_TEST_SUITE_P(Firmware, FirmwareMission,
                         ::testing::Values(FirmwareCase{FirmwareKind::ArduPilot, "missions/demo.yaml", true},
                                           FirmwareCase{FirmwareKind::Px4, "missions/demo.yaml", true},
                                           FirmwareCase{FirmwareKind::ArduPilot, "missions/parkour.yaml"},
                                           FirmwareCase{FirmwareKind::Px4, "missions/parkour.yaml"}),
                         [](const auto& p) {
                           const std::string& m = p.param.mission;
                           return std::string(to_string(p.param.kind)) + "_" +
                                  m.substr(m.rfind('/') + 1, m.rfind('.') - m.rfind('/') - 1);
                         });

// The bends scene (tests/missions/bends.yaml: four drones, every shot type, one GPS-tracked cyclist) on a
// mixed fleet: d1 and d2 on ArduPilot, d3 and d4 on PX4, at 2x (their clocks too), as BendsScene flies
// it on the simulator (its shots up to the mission's 10 m/s).
TEST(FirmwareMixedFleet, TheBendsSceneOnTwoArduPilotAndTwoPx4VehiclesFliesEveryShot) {
  for (const auto kind : {FirmwareKind::ArduPilot, FirmwareKind::Px4})
    if (const auto why = firmware_missing(kind); !why.empty()) GTEST_SKIP() << why;
  // Arrange
  TempDir dir;
  const std::string mission = "tests/missions/bends.yaml";
  // PX4's simulated pack drains to SIM_BAT_MIN_PCT (50 % by default) and stays there: at half a battery
  // the planner cannot give d3 and d4 all their shots. A full pack's stand-in: 95 %.
  FirmwareOptions o;
  o.speedup = 2.0;
  FirmwareFleet ardupilot(FirmwareKind::ArduPilot, source(mission), dir.file("sitl-ardupilot"), o, {"d1", "d2"});
  FirmwareOptions full_pack = o;
  full_pack.params = {{"SIM_BAT_MIN_PCT", "95"}};
  FirmwareFleet px4(FirmwareKind::Px4, source(mission), dir.file("sitl-px4"), full_pack, {"d3", "d4"});
  ASSERT_EQ(ardupilot.wait_ready(std::chrono::seconds(120)), "");
  ASSERT_EQ(px4.wait_ready(std::chrono::seconds(120)), "");
  std::vector<std::string> extra = px4.run_args();
  extra.insert(extra.end(), {"--set", "shot_executor.tracking.max_speed=10"});
  // Act: START_RACE at 45 s, when the planner, from these vehicles' take-off and speed, has every drone
  // at its first start on time.
  const FirmwareRun run = fly_on_firmware(ardupilot, mission, dir, {{"START_RACE", 45.0}}, extra);
  // Assert: each drone on the autopilot it was given; every shot done; all landed.
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const auto& [drone, kind] : {std::pair{"d1", "ardupilot"}, {"d2", "ardupilot"}, {"d3", "px4"}, {"d4", "px4"}}) {
    const std::string log = read_file(run.out + "/logs/ual-" + std::string(drone) + ".log");
    EXPECT_NE(log.find(std::string("is ") + kind), std::string::npos) << drone << ":\n" << log.substr(0, 3000);
  }
  for (const auto& s : run.report["shots"]) {
    EXPECT_EQ(s["status"], "done") << s.dump();
    std::cout << s["id"].get<std::string>() << " on " << s["drone"].get<std::string>() << ": position "
              << s.value("position_error_rms_settled_m", json()) << " m, pointing "
              << s.value("pointing_error_rms_settled_deg", json()) << " deg\n";
  }
  for (const auto& d : run.report["drones"]) EXPECT_EQ(d["landed"], true) << d.dump();
}

}  // namespace
}  // namespace cf::test
