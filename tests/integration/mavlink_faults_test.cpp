// Faults over MAVLink in a flown mission: tests/missions/contingency_battery.yaml (drone1 films
// "tower" from GO, t=55 s, to t=80 s; "finish" is left for whoever can fly it at FINISH, t=115 s) with
// every drone's autopilot served by the simulator over MAVLink and the vehicle layers' MAVLink backend.
//  - drone1's autopilot refuses to arm (its pre-arm checks fail): drone1 stays landed, its take-off fails
//    with the autopilot's words, the ground re-plans around it and drone2 films "finish";
//  - the link between drone1's companion and its autopilot is cut for 2 s mid-shot: the vehicle layer's
//    emergency, the autopilot's failsafe seen when the link is back, then the emergency landing by the
//    drone's policy, and drone2 films "finish".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cf/common/geometry.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

// At 4x: the layer's 1.5 s heartbeat timeout is 0.4 s of wall time, which a loaded 2-core machine keeps.
constexpr double kSpeed = 4.0;
constexpr double kGo = 55.0, kFaultAt = 65.0, kCut = 2.0;

struct FaultRun {
  ProcessResult process;
  json report;
  std::string logs;
};

FaultRun fly_with_fault(const TempDir& dir, const std::string& fault, const std::string& dialect,
                        const std::vector<std::string>& settings = {}) {
  const std::string mission = dir.file("mission.yaml");
  write_file(mission, contingency_mission_with_fault(fault));
  const std::vector<std::string> argv{bin("cinefleet"), "run",
                                      "--no-record",    mission,
                                      "--layout",       "per-drone",
                                      "--speed",        std::to_string(kSpeed),
                                      "--domain",       std::to_string(unique_domain_id()),
                                      "--out",          dir.file("out"),
                                      "--timeout",      "250",
                                      "--set",          "ual.backend=mavlink",
                                      "--set",          "simulator.mavlink.dialect=" + dialect};
  std::vector<std::string> all = argv;
  for (const auto& s : settings) all.insert(all.end(), {"--set", s});
  FaultRun r{run_process(all, std::chrono::seconds(150)), json(), dir.file("out/logs")};
  if (r.process.exit_code != -1) r.report = json::parse(read_file(dir.file("out/report.json")), nullptr, false);
  return r;
}

const json* drone_entry(const json& report, const std::string& id) {
  for (const auto& d : report["drones"]) {
    if (d["id"] == id) return &d;
  }
  return nullptr;
}

std::vector<json> contingencies_of(const json& report, const std::string& drone, const std::string& kind) {
  std::vector<json> out;
  for (const auto& c : report["contingencies"]) {
    if (c["drone"] == drone && c["kind"] == kind) out.push_back(c);
  }
  return out;
}

bool has(const json& c, const std::string& words) {
  return c["message"].get<std::string>().find(words) != std::string::npos;
}

void expect_finish_flown_by_drone2(const json& report) {
  const json* finish = report_shot(report, "finish");
  ASSERT_NE(finish, nullptr);
  EXPECT_EQ((*finish)["status"], "done") << finish->dump();
  EXPECT_EQ((*finish)["drone"], "drone2") << finish->dump();
  const json* replanned = report_contingency(report, "", "re-planned");
  ASSERT_NE(replanned, nullptr) << report["contingencies"].dump(1);
  EXPECT_NE((*replanned)["message"].get<std::string>().find("finish -> drone2"), std::string::npos)
      << (*replanned)["message"];
}

TEST(MavlinkFaults, ArmingRefusedKeepsTheDroneLandedAndItsShotIsReplannedWithTheReason) {
  // Arrange: drone1's autopilot (ArduPilot) refuses to arm for the whole mission; the layers wait 10 s
  // for it to be ready (the default, 90 s, covers an EKF still starting up, and would leave no time to
  // re-plan before GO).
  TempDir dir;
  // Act
  const FaultRun r =
      fly_with_fault(dir, "{at: 0, arming_refused: 1000}", "ardupilot", {"ual.mavlink.ready_timeout=10"});
  // Assert
  ASSERT_NE(r.process.exit_code, -1) << r.process.output;
  ASSERT_TRUE(r.report.is_object()) << r.process.output;
  const json* drone1 = drone_entry(r.report, "drone1");
  ASSERT_NE(drone1, nullptr);
  EXPECT_EQ((*drone1)["landed"], true);
  double highest = -1e9;
  for (const auto& row : drone_truth_rows(dir.file("out"))) {
    if (row.id == "drone1") highest = std::max(highest, row.z);
  }
  EXPECT_LT(highest, 0.1) << "drone1 left the ground";
  // The reason, in the autopilot's words, in the report: the drone's contingency and its take-off.
  const auto other = contingencies_of(r.report, "drone1", "other");
  ASSERT_FALSE(other.empty()) << r.report["contingencies"].dump(1);
  EXPECT_TRUE(has(other[0], "the autopilot was not ready to arm after 10 s: its pre-arm checks do not pass"))
      << other[0]["message"];
  EXPECT_TRUE(has(other[0], "it refused ARM: MAV_RESULT_DENIED (2)")) << other[0]["message"];
  EXPECT_TRUE(has(other[0], "PreArm: 3D Accel calibration needed")) << other[0]["message"];
  std::cout << "drone1: " << other[0]["message"] << " at t=" << other[0]["time"] << " s\n";
  EXPECT_LT(other[0]["time"].get<double>(), kGo) << "refused in time for the plan to go round it";
  // "tower" was drone1's by the mission (drone: drone1): nobody else may fly it.
  const json* tower = report_shot(r.report, "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_NE((*tower)["status"], "done") << tower->dump();
  expect_finish_flown_by_drone2(r.report);
}

TEST(MavlinkFaults, TheAutopilotLinkCutMidShotIsAnEmergencyTheFailsafeIsSeenAndTheDroneLandsByItsPolicy) {
  // Arrange: drone1's link to its autopilot (PX4) cut for 2 s at t=65 s, in the middle of "tower".
  TempDir dir;
  // Act
  const FaultRun r = fly_with_fault(dir, "{at: 65, autopilot_link_loss: 2}", "px4");
  // Assert
  ASSERT_NE(r.process.exit_code, -1) << r.process.output;
  ASSERT_TRUE(r.report.is_object()) << r.process.output;
  const auto autopilot = contingencies_of(r.report, "drone1", "autopilot");
  std::string all;
  for (const auto& c : autopilot) all += c["message"].get<std::string>() + " (t=" + c["time"].dump() + ")\n";
  std::cout << all;
  // Lost: the layer (its state 1 s late), and the scheduler's decision.
  const auto lost =
      std::find_if(autopilot.begin(), autopilot.end(), [](const json& c) { return has(c, "no autopilot state for"); });
  ASSERT_NE(lost, autopilot.end()) << all;
  EXPECT_GE((*lost)["time"].get<double>(), kFaultAt + 0.9);
  EXPECT_LT((*lost)["time"].get<double>(), kFaultAt + 1.5);
  const auto left = std::find_if(autopilot.begin(), autopilot.end(),
                                 [](const json& c) { return has(c, "the autopilot's own failsafe has it"); });
  ASSERT_NE(left, autopilot.end()) << all;
  // Back: PX4's offboard-loss failsafe (COM_OF_LOSS_T, 1 s) had put it in AUTO.LOITER: seen.
  const auto back = std::find_if(autopilot.begin(), autopilot.end(),
                                 [](const json& c) { return has(c, "the autopilot's state is back after"); });
  ASSERT_NE(back, autopilot.end()) << all;
  EXPECT_TRUE(has(*back, "px4 in AUTO.LOITER, armed")) << (*back)["message"];
  EXPECT_GE((*back)["time"].get<double>(), kFaultAt + kCut);
  EXPECT_LT((*back)["time"].get<double>(), kFaultAt + kCut + 1.0);
  // Then the policy's emergency landing, flown through MAVLink again.
  const auto landing = std::find_if(autopilot.begin(), autopilot.end(),
                                    [](const json& c) { return has(c, "the vehicle layer has the autopilot back: "); });
  ASSERT_NE(landing, autopilot.end()) << all;
  const json* tower = report_shot(r.report, "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_EQ((*tower)["status"], "failed") << tower->dump();
  const json* drone1 = drone_entry(r.report, "drone1");
  ASSERT_NE(drone1, nullptr);
  EXPECT_EQ((*drone1)["landed"], true);
  // While the link was cut it hovered (the shot is a hover over the tower, the failsafe holds): it never
  // fell or flew off; after, it landed where its policy said.
  double drift = 0.0;
  std::optional<Vec3> at_cut;
  for (const auto& row : drone_truth_rows(dir.file("out"))) {
    if (row.id != "drone1" || row.t < kFaultAt || row.t > kFaultAt + kCut) continue;
    const Vec3 p(row.x, row.y, row.z);
    if (!at_cut) at_cut = p;
    drift = std::max(drift, (p - *at_cut).norm());
  }
  ASSERT_TRUE(at_cut) << "no truth rows during the cut";
  EXPECT_LT(drift, 1.0);
  expect_finish_flown_by_drone2(r.report);
  // The autopilot's side: the cut, and its failsafe while the link was cut (its own log: its words never
  // crossed the link).
  EXPECT_NE(log_lines_with(r.logs, "drone1's autopilot link cut (an injected fault)"), "");
  EXPECT_NE(log_lines_with(r.logs, "drone1's autopilot says: Failsafe activated: no offboard signal"), "");
}

}  // namespace
}  // namespace cf::test
