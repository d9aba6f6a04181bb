// The real autopilot firmware flies the missions: ArduPilot Copter 4.7-dev SITL and PX4 SITL (SIH), one
// vehicle per drone homed at its start, the vehicle layer's MAVLink backend with its default settings
// (the fence required), every figure of the report measured from the vehicles' own telemetry. Skipped,
// saying why, where the firmware is not there (CF_FIRMWARE_DIR).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <thread>

#include "cf/test/firmware.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"
#include "firmware_run.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

class FirmwareMission : public ::testing::TestWithParam<FirmwareKind> {
 protected:
  void SetUp() override {
    if (const auto why = firmware_missing(GetParam()); !why.empty()) GTEST_SKIP() << why;
  }
  TempDir dir_;
};

TEST_P(FirmwareMission, FliesTheDemoOnTwoVehiclesAtRealTimeWithEveryShotWithinTheBars) {
  // Arrange: demo.yaml's two drones, each on its own SITL vehicle, at 1x; START_RACE pressed by hand at
  // t = 30 s (PX4's take-off is too slow for the mission's t = 25), 3 s ahead (its shots run up).
  FirmwareFleet fleet(GetParam(), source("missions/demo.yaml"), dir_.file("sitl"), FirmwareOptions{});
  ASSERT_EQ(fleet.wait_ready(std::chrono::seconds(120)), "");
  // Act
  const FirmwareRun run = fly_on_firmware(fleet, "missions/demo.yaml", dir_, {{"START_RACE", 30.0}});
  // Assert
  ASSERT_EQ(run.exit_code, 0) << run.output;
  expect_every_shot_within_the_bars(run);
  expect_the_fence_accepted(run, {"drone1", "drone2"});
}

INSTANTIATE_TEST_SUITE_P(Firmware, FirmwareMission, ::testing::Values(FirmwareKind::ArduPilot, FirmwareKind::Px4),
                         [](const auto& p) { return std::string(to_string(p.param)); });

}  // namespace
}  // namespace cf::test
