// Issue 18: a whole mission through MAVLink. parkour.yaml flown with the simulator's autopilot over DDS,
// then with every drone's autopilot, gimbal and camera served over MAVLink 2 on UDP (PX4's behaviour, or
// ArduPilot's) and the vehicle layer's MAVLink backend: the same shots done, the footage as good (within
// 1.2x + 15 mm, over the mission), the drones starting together on START_RACE, nothing lost on the links.
//
// At 2x: the MAVLink path adds a UDP hop and two thread wakes each way (tens of microseconds of wall
// time, docs/benchmarks.md), which the mission clock multiplies: at 8x on the 2-core VM the position
// error was 1.1-1.35x the simulator backend's, at 2x 1.04x.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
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

// One flight through MAVLink with `dialect`'s autopilots, checked against the simulator backend's.
void expect_as_good_as(const FlownMission& sim, const std::string& dialect) {
  // Act
  TempDir mavlink_dir;
  const auto mavlink =
      fly_in_one_process("missions/parkour.yaml", mavlink_dir, 2.0,
                         {"--set", "ual.backend=mavlink", "--set", "simulator.mavlink.dialect=" + dialect});
  // Assert
  SCOPED_TRACE(dialect);
  ASSERT_EQ(mavlink.exit_code, 0) << mavlink.output;
  const auto base = json::parse(sim.report_json);
  const auto flown = json::parse(mavlink.report_json);
  ASSERT_EQ(flown["shots"].size(), base["shots"].size());
  for (std::size_t i = 0; i < base["shots"].size(); ++i) {
    EXPECT_EQ(flown["shots"][i]["id"], base["shots"][i]["id"]);
    EXPECT_EQ(flown["shots"][i]["status"], "done") << flown["shots"][i]["id"];
  }
  // Both backends' errors are a few centimetres and a tenth of a degree. 0.05 deg of slack is the
  // simulator backend's own run-to-run scatter in pointing. In position the slack is 15 mm: alone on this
  // VM the ratio was 1.18-1.22x (inside 5 mm), but the project's CI machine flew 1.30x and 1.45x of
  // 22 mm, 7-10 mm more, the UDP hop's wall-time delay times the mission clock's 2x. A wrong frame, a
  // lost stream or a late setpoint costs decimetres to metres; 15 mm still tells those apart.
  const Footage a = footage_of(base), b = footage_of(flown);
  std::cout << dialect << ": position " << b.position << " m against " << a.position << " (" << b.position / a.position
            << "x), pointing " << b.pointing << " deg against " << a.pointing << ", START_RACE skew "
            << flown["event_start_skew_ms"]["START_RACE"] << " ms\n";
  EXPECT_LE(b.position, 1.2 * a.position + 0.015) << "simulator " << a.position << " m, MAVLink " << b.position;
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

// Both dialects against one simulator-backend run, in turn: the comparison is of timing, so the test
// runs alone (ctest RUN_SERIAL; beside the suite's heaviest runs on a fresh machine both dialects were
// 1.5x in position and 3.4x in pointing).
TEST(MavlinkBackend, FliesParkourAsTheSimulatorBackendDoesWithPx4AndArduPilot) {
  // Arrange
  TempDir sim_dir;
  const auto sim = fly_in_one_process("missions/parkour.yaml", sim_dir, 2.0);
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  // Act, Assert
  expect_as_good_as(sim, "px4");
  expect_as_good_as(sim, "ardupilot");
}

}  // namespace
}  // namespace cf::test
