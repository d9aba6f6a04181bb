// Faults on the real autopilot firmware: tests/missions/contingency_battery.yaml without its simulated
// fault (drone1 films "tower" from GO, t=55 s, to t=80 s; "finish", from FINISH at t=115 s, is left for
// whoever can fly it), each drone on its own SITL vehicle, at 2x (the autopilots' clocks too: these are
// about what happens, not about footage at real time; at 4x a SITL vehicle starved of the CPU by a
// loaded machine went a quarter of a second of wall time without a state, the layer's 1 s of mission
// time).
//  - ArduPilot with its GPS off (SIM_GPS1_ENABLE 0), PX4 expecting a second compass (SYS_HAS_MAG 2):
//    never ready to arm; drone1's take-off is refused with the autopilot's own words in the report (PX4's
//    arming checks' EVENTs read in words), and drone2 films "finish";
//  - drone1's link to its autopilot cut for 2 s mid-shot: the vehicle layer's emergency, the autopilot
//    seen again, the emergency landing by the drone's policy, drone2 films "finish";
//  - a mission started before ArduPilot's EKF has a position (40 s of its clock after boot): the drone
//    waits and flies;
//  - a companion gone wrong driving drone1 east at 8 m/s, mid-shot, at the fence the vehicle layer
//    uploaded (the mission's geofence, its east side 60 m off): the autopilot holds the drone at it by
//    its own fence action (PX4's default, Hold; ArduPilot's fence enabled, FENCE_ENABLE 1, its default
//    action, RTL), the layer sees it take the drone, the report says why, drone2 films "finish";
//  - drone1's simulated pack drained in flight to its autopilot's low-battery failsafe level, a few
//    seconds into "tower" (the failsafe's action left at each firmware's default: a warning), on ArduPilot
//    and PX4: the low-battery contingency (in ArduPilot's words), the emergency landing, drone2 films
//    "finish".
#include <gtest/gtest.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "cf/test/firmware.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"
#include "firmware_run.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

constexpr double kSpeed = 2.0;
const std::vector<std::pair<std::string, double>> kEvents{{"GO", 55.0}, {"FINISH", 115.0}};

// `boot_speedup` 1: switched on with the mission, its EKF's start-up at the mission's clock.
FirmwareOptions fast(double boot_speedup = 10.0) {
  FirmwareOptions o;
  o.speedup = kSpeed;
  o.boot_speedup = boot_speedup;
  return o;
}

std::string contingency_mission(const TempDir& dir) {
  const std::string file = dir.file("mission.yaml");
  write_file(file, contingency_mission_with_fault(""));
  return file;
}

std::vector<json> contingencies_of(const json& report, const std::string& drone) {
  std::vector<json> out;
  for (const auto& c : report["contingencies"]) {
    if (c["drone"] == drone) out.push_back(c);
  }
  return out;
}

void expect_finish_flown_by_drone2(const json& report) {
  const json* finish = report_shot(report, "finish");
  ASSERT_NE(finish, nullptr);
  EXPECT_EQ((*finish)["status"], "done") << finish->dump();
  EXPECT_EQ((*finish)["drone"], "drone2") << finish->dump();
}

// The mission with drone1's vehicle started with `drone1_options` (it will not arm) and drone2's ready; the
// layers wait 10 s for drone1's readiness.
FirmwareRun fly_with_drone1_unready(FirmwareKind kind, const FirmwareOptions& drone1_options, const TempDir& dir) {
  const std::string mission = contingency_mission(dir);
  FirmwareFleet drone1(kind, mission, dir.file("sitl-drone1"), drone1_options, {"drone1"});
  FirmwareFleet drone2(kind, mission, dir.file("sitl-drone2"), fast(), {"drone2"});
  EXPECT_EQ(drone2.wait_ready(std::chrono::seconds(120)), "");
  std::vector<std::string> extra = drone1.run_args();
  extra.insert(extra.end(), {"--set", "ual.mavlink.ready_timeout=10"});
  return fly_on_firmware(drone2, mission, dir, kEvents, extra);
}

// The first contingency drone1 told ("" with a failure where there is none).
std::string first_contingency_of_drone1(const FirmwareRun& run) {
  const auto says = contingencies_of(run.report, "drone1");
  EXPECT_FALSE(says.empty()) << run.report["contingencies"].dump(1);
  return says.empty() ? std::string() : says.front()["message"].get<std::string>();
}

TEST(FirmwareFaults, APreArmFailureRefusesTheTakeOffAndTheShotIsReplannedWithArduPilotsReason) {
  if (const auto why = firmware_missing(FirmwareKind::ArduPilot); !why.empty()) GTEST_SKIP() << why;
  // Arrange: drone1's ArduPilot without a GPS (never ready: not waited for).
  TempDir dir;
  FirmwareOptions no_gps = fast(1.0);
  no_gps.params = {{"SIM_GPS1_ENABLE", "0"}};
  // Act
  const FirmwareRun run = fly_with_drone1_unready(FirmwareKind::ArduPilot, no_gps, dir);
  // Assert: drone1 never flew; why, in ArduPilot's words; "finish" re-planned onto drone2 ("tower" was
  // drone1's alone: the mission ends failed, exit 1).
  ASSERT_EQ(run.exit_code, 1) << run.output;
  const std::string message = first_contingency_of_drone1(run);
  EXPECT_NE(message.find("take-off failed"), std::string::npos) << message;
  EXPECT_NE(message.find("not ready to arm after 10 s"), std::string::npos) << message;
  EXPECT_NE(message.find("it said \"Arm: GPS 1: Bad fix\""), std::string::npos) << message;
  std::cout << "drone1: " << message << "\n";
  const json* tower = report_shot(run.report, "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_NE((*tower)["status"], "done");
  EXPECT_NE((*tower)["reason"].get<std::string>().find("GPS 1: Bad fix"), std::string::npos) << tower->dump();
  expect_finish_flown_by_drone2(run.report);
}

TEST(FirmwareFaults, APx4PreArmFailureRefusesTheTakeOffWithItsArmingChecksWords) {
  if (const auto why = firmware_missing(FirmwareKind::Px4); !why.empty()) GTEST_SKIP() << why;
  // Arrange: drone1's PX4 made to expect a second compass (SYS_HAS_MAG 2: it refuses to arm; its
  // SYS_STATUS says nothing of it, so the layer tries, a few times over its arming grace); its events read
  // in words from its build's metadata (FirmwareFleet::run_args).
  TempDir dir;
  FirmwareOptions one_compass_short = fast();
  one_compass_short.params = {{"SYS_HAS_MAG", "2"}};
  // Act
  const FirmwareRun run = fly_with_drone1_unready(FirmwareKind::Px4, one_compass_short, dir);
  // Assert: drone1 never flew; why, in the words of PX4's arming checks (its EVENTs); "finish" re-planned
  // onto drone2.
  ASSERT_EQ(run.exit_code, 1) << run.output;
  const std::string message = first_contingency_of_drone1(run);
  std::cout << "drone1: " << message << "\n";
  EXPECT_NE(message.find("take-off failed"), std::string::npos) << message;
  EXPECT_NE(message.find("the autopilot refused ARM"), std::string::npos) << message;
  EXPECT_NE(message.find("\"Found 1 compass (required: 2)\""), std::string::npos) << message;
  const json* tower = report_shot(run.report, "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_NE((*tower)["status"], "done");
  expect_finish_flown_by_drone2(run.report);
}

class FirmwareLinkCut : public ::testing::TestWithParam<FirmwareKind> {};

TEST_P(FirmwareLinkCut, MidShotIsAnEmergencyTheAutopilotIsSeenAgainAndTheDroneLandsByItsPolicy) {
  if (const auto why = firmware_missing(GetParam()); !why.empty()) GTEST_SKIP() << why;
  // Arrange
  TempDir dir;
  const std::string mission = contingency_mission(dir);
  FirmwareFleet fleet(GetParam(), mission, dir.file("sitl"), fast());
  ASSERT_EQ(fleet.wait_ready(std::chrono::seconds(120)), "");
  // Act: drone1's link cut for 2 s of mission time at t=65 s, in the middle of "tower".
  std::thread cutter([&] {
    const int domain = unique_domain_id();
    if (!reach_mission_time(domain, 65.0, std::chrono::seconds(200))) return;
    fleet.cut_link("drone1", true);
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(2000 / kSpeed)));
    fleet.cut_link("drone1", false);
  });
  const FirmwareRun run = fly_on_firmware(fleet, mission, dir, kEvents);
  cutter.join();
  // Assert: the emergency, the autopilot back, drone1 landed; "tower" interrupted (the mission ends
  // failed, exit 1); drone2 films "finish".
  ASSERT_EQ(run.exit_code, 1) << run.output;
  const auto drone1_says = contingencies_of(run.report, "drone1");
  ASSERT_FALSE(drone1_says.empty()) << run.report["contingencies"].dump(1);
  std::string all;
  for (const auto& c : drone1_says) all += c["message"].get<std::string>() + "\n";
  // Silent for a second: its state (ual.state_timeout) or any frame (ual.mavlink.link_timeout), whichever
  // the layer notices first.
  const bool lost = all.find("no autopilot state for 1.") != std::string::npos ||
                    all.find("nothing from the autopilot for 1.") != std::string::npos;
  EXPECT_TRUE(lost) << all;
  EXPECT_NE(all.find("the autopilot's own failsafe has it"), std::string::npos) << all;
  // Back once its heartbeat is heard again as well: PX4 beats once a second, so up to a second after the
  // cut's 2 s.
  std::smatch back;
  ASSERT_TRUE(std::regex_search(all, back, std::regex("the autopilot's state is back after ([0-9.]+) s"))) << all;
  EXPECT_GE(std::stod(back[1]), 2.0) << all;
  EXPECT_LT(std::stod(back[1]), 3.2) << all;
  EXPECT_NE(all.find("the vehicle layer has the autopilot back: flying"), std::string::npos) << all;
  std::cout << all;
  const json* tower = report_shot(run.report, "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_NE((*tower)["status"], "done") << tower->dump();
  for (const auto& d : run.report["drones"]) EXPECT_EQ(d["landed"], true) << d.dump();
  expect_finish_flown_by_drone2(run.report);
}

INSTANTIATE_TEST_SUITE_P(Firmware, FirmwareLinkCut, ::testing::Values(FirmwareKind::ArduPilot, FirmwareKind::Px4),
                         [](const auto& p) { return std::string(to_string(p.param)); });

class FirmwareFence : public ::testing::TestWithParam<FirmwareKind> {};

// The farthest east drone1 flew (its own position estimate, as recorded).
double farthest_east(const FirmwareRun& run, const std::string& drone) {
  const auto states = run_process(
      {bin("cinefleet"), "echo", "onboard/vehicle_state", "--drone", drone, "--from", run.out + "/run.mcap"},
      std::chrono::seconds(60));
  double east = -INFINITY;
  std::istringstream in(states.output);
  for (std::string line; std::getline(in, line);) {
    const json s = json::parse(line, nullptr, false);
    if (s.is_object() && s.contains("position")) east = std::max(east, s["position"][0].get<double>());
  }
  return east;
}

TEST_P(FirmwareFence, ADroneDrivenAtItIsHeldByTheAutopilotAndTheReportSaysWhy) {
  if (const auto why = firmware_missing(GetParam()); !why.empty()) GTEST_SKIP() << why;
  // Arrange: ArduPilot's fence enabled (PX4's is on whenever one is uploaded).
  TempDir dir;
  const std::string mission = contingency_mission(dir);
  FirmwareOptions fenced = fast();
  const bool ardupilot = GetParam() == FirmwareKind::ArduPilot;
  // ArduPilot's fence avoidance (AVOID_ENABLE's default) stops a GUIDED drone short of the fence without
  // a breach or a word (28 m short from 8 m/s): the fence's own action is what is tested here.
  // Its default circle (150 m round home) widened: the mission's polygon is the fence met (the polygon
  // alone, FENCE_TYPE 4, fails its pre-arm checks until the layer uploads it, after they were waited for).
  if (ardupilot)
    fenced.drone_params["drone1"] = {{"FENCE_ENABLE", "1"}, {"FENCE_RADIUS", "1000"}, {"AVOID_ENABLE", "0"}};
  FirmwareFleet fleet(GetParam(), mission, dir.file("sitl"), fenced);
  ASSERT_EQ(fleet.wait_ready(std::chrono::seconds(120)), "");
  // Act: from t=65 s, in the middle of "tower" at x = 60 m, 20 s of mission time driven east at 8 m/s
  // (the geofence's east side at x = 120 m).
  std::thread driver([&] {
    const int domain = unique_domain_id();
    if (!reach_mission_time(domain, 65.0, std::chrono::seconds(200))) return;
    fleet.drive("drone1", Vec3(0.0, 8.0, 0.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(20000 / kSpeed)));
    fleet.drive("drone1", std::nullopt);
  });
  // PX4's Hold keeps drone1 up: the run gives up once drone2 has filmed "finish" and landed (t~175 s).
  const FirmwareRun run = fly_on_firmware(fleet, mission, dir, kEvents, {}, 3.0, ardupilot ? 400.0 : 200.0);
  driver.join();
  // Assert: held within its braking of the fence (from 8 m/s), the autopilot's taking seen and told in its
  // words (PX4's EVENTs read in words); "tower" interrupted (exit 1); drone2 films "finish". ArduPilot's
  // RTL lands drone1 at home; PX4's Hold keeps it hovering where it stopped, the autopilot's to end (a
  // crew that wants it down sets GF_ACTION to Land or Return): the layer does not take a failsafe back.
  ASSERT_EQ(run.exit_code, 1) << run.output;
  const double east = farthest_east(run, "drone1");
  std::cout << "drone1 held at most " << east - 120.0 << " m past the fence\n";
  EXPECT_GT(east, 118.0);
  EXPECT_LT(east, 120.0 + 20.0);
  std::string all;
  for (const auto& c : contingencies_of(run.report, "drone1"))
    all += c["kind"].get<std::string>() + ": " + c["message"].get<std::string>() + "\n";
  std::cout << all;
  EXPECT_NE(all.find(ardupilot ? "the autopilot left offboard for RTL on its own" : "the autopilot left offboard for"),
            std::string::npos)
      << all;
  EXPECT_TRUE(std::regex_search(all, std::regex(ardupilot ? "it said \"[^\"]*[Ff]ence" : "\"Geofence violation")))
      << all;
  const json* tower = report_shot(run.report, "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_NE((*tower)["status"], "done") << tower->dump();
  for (const auto& d : run.report["drones"]) {
    if (d["id"] == "drone2" || ardupilot) {
      EXPECT_EQ(d["landed"], true) << d.dump();
    } else {
      EXPECT_EQ(d["flight_state_end"], "emergency") << d.dump();
    }
  }
  expect_finish_flown_by_drone2(run.report);
}

INSTANTIATE_TEST_SUITE_P(Firmware, FirmwareFence, ::testing::Values(FirmwareKind::ArduPilot, FirmwareKind::Px4),
                         [](const auto& p) { return std::string(to_string(p.param)); });

class FirmwareBatteryFailsafe : public ::testing::TestWithParam<FirmwareKind> {};

TEST_P(FirmwareBatteryFailsafe, InFlightIsTheLowBatteryContingency) {
  if (const auto why = firmware_missing(GetParam()); !why.empty()) GTEST_SKIP() << why;
  // Arrange: drone1's pack drained early, its autopilot calling it low well above the drone's own 15 %.
  // ArduPilot: 300 mAh, low at 120 mAh left (SITL draws about 8 mAh a second of hover); PX4: SIH's
  // battery emptied in 40 s of flight, low at 30 % (BAT_LOW_THR), after 28 s.
  TempDir dir;
  const std::string mission = contingency_mission(dir);
  FirmwareOptions small_pack = fast();
  const bool ardupilot = GetParam() == FirmwareKind::ArduPilot;
  small_pack.drone_params["drone1"] =
      ardupilot ? std::vector<std::pair<std::string, std::string>>{{"BATT_CAPACITY", "300"}, {"BATT_LOW_MAH", "120"}}
                : std::vector<std::pair<std::string, std::string>>{
                      {"SIM_BAT_DRAIN", "40"}, {"SIM_BAT_MIN_PCT", "0"}, {"BAT_LOW_THR", "0.3"}};
  FirmwareFleet fleet(GetParam(), mission, dir.file("sitl"), small_pack);
  ASSERT_EQ(fleet.wait_ready(std::chrono::seconds(120)), "");
  // Act
  const FirmwareRun run = fly_on_firmware(fleet, mission, dir, kEvents);
  // Assert: the autopilot's failsafe told (with its words where it says them in text: PX4 says them in
  // EVENTs) and taken as the contingency, well above the drone's own 15 %; "tower" interrupted (the
  // mission ends failed, exit 1), drone1 landed, drone2 films "finish".
  ASSERT_EQ(run.exit_code, 1) << run.output;
  std::string all;
  for (const auto& c : contingencies_of(run.report, "drone1")) {
    all += c["kind"].get<std::string>() + ": " + c["message"].get<std::string>() + "\n";
  }
  std::cout << all;
  std::smatch low;
  ASSERT_TRUE(std::regex_search(all, low, std::regex("the autopilot's battery failsafe: low with ([0-9]+) % left")))
      << all;
  EXPECT_GT(std::stoi(low[1]), 25) << all;
  if (ardupilot) {
    EXPECT_NE(all.find("(it said \"Battery 1 is low 12.60V used "), std::string::npos) << all;
    EXPECT_NE(all.find("\"Battery Failsafe\")"), std::string::npos) << all;
  }
  EXPECT_NE(all.find("low battery: the autopilot says so with"), std::string::npos) << all;
  const json* tower = report_shot(run.report, "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_NE((*tower)["status"], "done") << tower->dump();
  EXPECT_NE((*tower)["reason"].get<std::string>().find("low battery"), std::string::npos) << tower->dump();
  for (const auto& d : run.report["drones"]) EXPECT_EQ(d["landed"], true) << d.dump();
  expect_finish_flown_by_drone2(run.report);
}

INSTANTIATE_TEST_SUITE_P(Firmware, FirmwareBatteryFailsafe,
                         ::testing::Values(FirmwareKind::ArduPilot, FirmwareKind::Px4),
                         [](const auto& p) { return std::string(to_string(p.param)); });

TEST(FirmwareFaults, AParameterTheFirmwareDoesNotKnowStopsTheWaitWithItsName) {
  if (const auto why = firmware_missing(FirmwareKind::ArduPilot); !why.empty()) GTEST_SKIP() << why;
  // Arrange: a low-battery level under a name ArduPilot does not have (its BATT_LOW_MAH is), beside one
  // it has.
  TempDir dir;
  const std::string mission = contingency_mission(dir);
  FirmwareOptions wrong = fast();
  wrong.params = {{"BATT_CAPACITY", "300"}, {"BATT_FS_LOW_MAH", "120"}};
  FirmwareFleet fleet(FirmwareKind::ArduPilot, mission, dir.file("sitl"), wrong, {"drone1"});
  // Act
  const std::string why = fleet.wait_ready(std::chrono::seconds(120));
  // Assert: named, and only it (ArduPilot starts with it all the same, silently).
  EXPECT_EQ(why,
            "drone1's ardupilot does not know BATT_FS_LOW_MAH (no PARAM_VALUE to PARAM_REQUEST_READ): a "
            "parameter it would ignore");
}

TEST(FirmwareFaults, AMissionStartedBeforeTheEkfHasAPositionWaitsForItAndFlies) {
  if (const auto why = firmware_missing(FirmwareKind::ArduPilot); !why.empty()) GTEST_SKIP() << why;
  // Arrange: ArduPilot booted with the mission (its EKF without a position for 40 s of its clock).
  TempDir dir;
  const std::string mission = contingency_mission(dir);
  FirmwareFleet fleet(FirmwareKind::ArduPilot, mission, dir.file("sitl"), fast(1.0));
  // Act: started at once, not waited for.
  const FirmwareRun run = fly_on_firmware(fleet, mission, dir, kEvents);
  // Assert: each take-off waited (armed only once the EKF was ready), then every shot done.
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const auto& a : run.log["actions"]) {
    if (a["kind"] != "take-off") continue;
    const double took = a["end"].get<double>() - a["start"].get<double>();
    EXPECT_GT(took, 20.0) << a.dump();
    std::cout << a["drone"].get<std::string>() << " take-off from " << a["start"] << " to " << a["end"] << " s\n";
  }
  for (const auto& s : run.report["shots"]) EXPECT_EQ(s["status"], "done") << s.dump();
}

}  // namespace
}  // namespace cf::test
