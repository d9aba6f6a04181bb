// Issue 18: a whole mission through MAVLink. parkour.yaml flown with the simulator's autopilot over DDS,
// then with every drone's autopilot, gimbal and camera served over MAVLink 2 on UDP (PX4's behaviour, or
// ArduPilot's) and the vehicle layer's MAVLink backend: the same shots done, the footage as good (within
// 1.2x, over the mission), the drones starting together on START_RACE, nothing lost on the links.
//
// At 2x: the MAVLink path adds a UDP hop and two thread wakes each way (tens of microseconds of wall
// time, docs/benchmarks.md), which the mission clock multiplies: at 8x on the 2-core VM the position
// error was 1.1-1.35x the simulator backend's, at 2x 1.04x.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

struct Footage {
  double position = 0.0;  // RMS over the shots of each shot's settled position error RMS, m
  double pointing = 0.0;  // the same of the pointing error, degrees
};

Footage footage_of(const json& report) {
  Footage f;
  const auto& shots = report["shots"];
  for (const auto& s : shots) {
    f.position += std::pow(s["position_error_rms_settled_m"].get<double>(), 2);
    f.pointing += std::pow(s["pointing_error_rms_settled_deg"].get<double>(), 2);
  }
  f.position = std::sqrt(f.position / static_cast<double>(shots.size()));
  f.pointing = std::sqrt(f.pointing / static_cast<double>(shots.size()));
  return f;
}

class MavlinkBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(MavlinkBackend, FliesParkourAsTheSimulatorBackendDoes) {
  // Arrange
  TempDir sim_dir, mavlink_dir;
  const auto sim = fly_in_one_process("missions/parkour.yaml", sim_dir, 2.0);
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  // Act
  const auto mavlink =
      fly_in_one_process("missions/parkour.yaml", mavlink_dir, 2.0,
                         {"--set", "ual.backend=mavlink", "--set", "simulator.mavlink.dialect=" + GetParam()});
  // Assert
  ASSERT_EQ(mavlink.exit_code, 0) << mavlink.output;
  const auto base = json::parse(sim.report_json);
  const auto flown = json::parse(mavlink.report_json);
  ASSERT_EQ(flown["shots"].size(), base["shots"].size());
  for (std::size_t i = 0; i < base["shots"].size(); ++i) {
    EXPECT_EQ(flown["shots"][i]["id"], base["shots"][i]["id"]);
    EXPECT_EQ(flown["shots"][i]["status"], "done") << flown["shots"][i]["id"];
  }
  // Both backends' errors are a few centimetres and a tenth of a degree; 5 mm and 0.05 deg of slack are
  // the run-to-run scatter of the simulator backend itself at that level.
  const Footage a = footage_of(base), b = footage_of(flown);
  EXPECT_LE(b.position, 1.2 * a.position + 0.005) << "simulator " << a.position << " m, MAVLink " << b.position;
  EXPECT_LE(b.pointing, 1.2 * a.pointing + 0.05) << "simulator " << a.pointing << " deg, MAVLink " << b.pointing;
  EXPECT_LE(flown["event_start_skew_ms"]["START_RACE"].get<double>(), 20.0);
  // Every frame on every drone's link arrived, none refused, no mode lost.
  for (const std::string drone : {"drone1", "drone2"}) {
    const std::string log = read_file(mavlink_dir.file("logs/ual-" + drone + ".log"));
    EXPECT_NE(log.find("frames in (0 lost, 0 bad CRC, 0 unknown"), std::string::npos)
        << log_lines_with(mavlink_dir.path() + "/logs", "MAVLink");
    EXPECT_NE(log.find(" 0 refusals, 0 modes lost"), std::string::npos)
        << log_lines_with(mavlink_dir.path() + "/logs", "MAVLink");
  }
}

INSTANTIATE_TEST_SUITE_P(Dialects, MavlinkBackend, ::testing::Values("px4", "ardupilot"),
                         [](const auto& p) { return p.param; });

}  // namespace
}  // namespace cf::test
