// A whole mission through MAVLink. parkour.yaml flown with the simulator's autopilot over DDS,
// then with every drone's autopilot, gimbal and camera served over MAVLink 2 on UDP (PX4's behaviour, or
// ArduPilot's) and the vehicle layer's MAVLink backend: the same shots done, the footage as good (within
// 1.2x + 15 mm, over the mission), the drones starting together on START_RACE, nothing lost on the links.
//
// At 2x: the MAVLink path adds a UDP hop and two thread wakes each way (tens of microseconds of wall
// time, docs/benchmarks.md), which the mission clock multiplies: at 8x on the 2-core VM the position
// error was 1.1-1.35x the simulator backend's, at 2x 1.04x. The two flights of a dialect fly at once,
// so that the machine's load is the same on both.
#include <gtest/gtest.h>

#include <cmath>
#include <future>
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

// A flight through MAVLink with `dialect`'s autopilots beside one with the simulator backend, both at
// once: each wall millisecond a tick waits for the CPU costs both alike.
class MavlinkBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(MavlinkBackend, FliesParkourAsTheSimulatorBackendDoes) {
  // Arrange
  const std::string dialect = GetParam();
  TempDir sim_dir, mavlink_dir;
  // Act
  const int sim_domain = another_domain_id();
  auto sim_run = std::async(std::launch::async,
                            [&] { return fly_in_one_process("missions/parkour.yaml", sim_dir, 2.0, {}, sim_domain); });
  const auto mavlink =
      fly_in_one_process("missions/parkour.yaml", mavlink_dir, 2.0,
                         {"--set", "ual.backend=mavlink", "--set", "simulator.mavlink.dialect=" + dialect});
  const auto sim = sim_run.get();
  // Assert
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  ASSERT_EQ(mavlink.exit_code, 0) << mavlink.output;
  const auto base = json::parse(sim.report_json);
  const auto flown = json::parse(mavlink.report_json);
  ASSERT_EQ(flown["shots"].size(), base["shots"].size());
  for (std::size_t i = 0; i < base["shots"].size(); ++i) {
    EXPECT_EQ(flown["shots"][i]["id"], base["shots"][i]["id"]);
    EXPECT_EQ(flown["shots"][i]["status"], "done") << flown["shots"][i]["id"];
  }
  // Both backends' errors are a few centimetres and a tenth of a degree. In position the slack is 15 mm:
  // alone on this VM the ratio was 1.18-1.22x (inside 5 mm), but the project's CI machine flew 1.30x and
  // 1.45x of 22 mm, 7-10 mm more, the UDP hop's wall-time delay times the mission clock's 2x. In pointing
  // it is 0.15 deg: the gimbal is sent angles alone (ArduPilot's manager takes angles or rates, not
  // both), which trail the simulator backend's angle and rate by a setpoint period on a turning camera,
  // 0.1 deg more on both dialects. A wrong frame, a lost stream or a late setpoint costs decimetres to
  // metres and degrees; the slack still tells those apart.
  const Footage a = footage_of(base), b = footage_of(flown);
  std::cout << dialect << ": position " << b.position << " m against " << a.position << " (" << b.position / a.position
            << "x), pointing " << b.pointing << " deg against " << a.pointing << ", START_RACE skew "
            << flown["event_start_skew_ms"]["START_RACE"] << " ms\n";
  EXPECT_LE(b.position, 1.2 * a.position + 0.015) << "simulator " << a.position << " m, MAVLink " << b.position;
  EXPECT_LE(b.pointing, 1.2 * a.pointing + 0.15) << "simulator " << a.pointing << " deg, MAVLink " << b.pointing;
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
