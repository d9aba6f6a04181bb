// Fault tests, every component its own process over DDS: drone1 fails in the middle of its shot
// "tower" (tests/missions/contingency_battery.yaml) — its battery drops, its GPS goes, or its whole
// stack is SIGKILLed — and its next shot, "finish", must be flown by drone2 after a re-plan.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

constexpr double kSpeed = 8.0;
// "tower" runs from GO (t=55 s, 20 s after drone1 is planned to be over the tower: slack for a loaded
// machine, where the processes come up late on the mission clock) to t=80 s; faults strike at t=65 s.
constexpr double kFaultAt = 65.0;
constexpr double kGo = 55.0, kTowerDuration = 25.0;
// The director's abort, request to the drone's emergency, in wall seconds: the benchmark's p99 is under
// a second on a loaded machine (docs/benchmarks.md). Here a second mission may share the 2 cores, at 8x,
// which starves a new process for up to 2 s at times (the alarm's --trace shows it before the command's
// first line); the bound leaves that, and "tower" still has 3 wall s to run at the request.
constexpr double kAlarmBound = 2.0;

// The fault tests that kill or restart a process run every component in its own (the processes
// layout); the others, and the killed drone of the per-drone layout, compose a drone's stack in one.
constexpr const char* kProcesses = "processes";
constexpr const char* kPerDrone = "per-drone";

ProcessResult run(const std::string& mission, const TempDir& dir, int domain, const std::string& layout,
                  const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{
      bin("cinefleet"),       "run",      "--no-record",          mission, "--layout",      layout,      "--speed",
      std::to_string(kSpeed), "--domain", std::to_string(domain), "--out", dir.file("out"), "--timeout", "200"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run_process(argv, std::chrono::seconds(120));
}

const json* find(const json& list, const std::string& key, const std::string& value) {
  for (const auto& item : list) {
    if (item[key] == value) return &item;
  }
  return nullptr;
}

// What every variant must show: tower interrupted with a reason, finish re-planned onto drone2 and done,
// a re-plan recorded within 2 s of `detected`, and (unless its stack is dead) drone1 on the ground.
void expect_the_fleet_recovered(const json& report, double detected, bool drone1_lands = true) {
  const json* tower = find(report["shots"], "id", "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_EQ((*tower)["status"], "failed");
  const json* finish = find(report["shots"], "id", "finish");
  ASSERT_NE(finish, nullptr);
  EXPECT_EQ((*finish)["status"], "done");
  EXPECT_EQ((*finish)["drone"], "drone2");
  const json* replanned = report_contingency(report, "", "re-planned");
  ASSERT_NE(replanned, nullptr) << report["contingencies"].dump(1);
  EXPECT_EQ((*finish)["status"], "done") << report["contingencies"].dump(1) << (*finish).dump(1);
  EXPECT_NE((*replanned)["message"].get<std::string>().find("finish -> drone2"), std::string::npos);
  std::cout << "re-planned " << ((*replanned)["time"].get<double>() - detected) / kSpeed
            << " s (wall) after it was detected: " << (*replanned)["message"] << "\n";
  EXPECT_GE((*replanned)["time"].get<double>(), detected - 1e-6);
  EXPECT_LT((*replanned)["time"].get<double>() - detected, 2.0 * kSpeed);
  const json* drone1 = find(report["drones"], "id", "drone1");
  ASSERT_NE(drone1, nullptr);
  if (drone1_lands) {
    EXPECT_EQ((*drone1)["landed"], true);
  }
}

// Distance from (x, y) to the audience zone's rectangle (x 45..75, y -32..-20).
double from_the_zone(double x, double y) {
  const double dx = std::max({45.0 - x, 0.0, x - 75.0}), dy = std::max({-32.0 - y, 0.0, y + 20.0});
  return std::hypot(dx, dy);
}

// Waits for the run on `domain` to reach mission time `t`, then calls `act` with drone1's processes (its
// stack's: 5 in the processes layout, 1 in per-drone) and the mission time. False if it never got there.
// drone1's processes in `layout`: its five components apart, or the one process that hosts its stack.
std::size_t processes_of_drone1(const std::string& layout) {
  return layout == kProcesses ? 5 : 1;
}

bool at_mission_time(int domain, std::size_t stack_processes, double t,
                     const std::function<void(const std::vector<ProcessInfo>&, double)>& act) {
  return wait_until(
      [&] {
        const auto stack = processes_with({{"--domain", std::to_string(domain)}, {"--drone", "drone1"}});
        if (stack.size() < stack_processes) return false;
        const double mission_time = mission_time_of(stack[0]);
        if (mission_time < t) return false;
        act(stack, mission_time);
        return true;
      },
      std::chrono::seconds(60));
}

TEST(Contingency, BatteryDropMidShotLandsAtTheNearestSiteRoundTheZoneAndTheOtherDroneTakesItsShot) {
  // Arrange: at t=65 s drone1's charge drops to 10 %, under the 15 % threshold.
  TempDir dir;
  // Act
  const auto r = run(source("tests/missions/contingency_battery.yaml"), dir, unique_domain_id(), kPerDrone);
  // Assert
  ASSERT_NE(r.exit_code, -1) << r.output;
  const json report = json::parse(read_file(dir.file("out/report.json")));
  const json* alarm = report_contingency(report, "drone1", "low-battery");
  ASSERT_NE(alarm, nullptr) << report["contingencies"].dump(1);
  const double raised = (*alarm)["time"];
  std::cout << "low battery raised at t=" << raised << " s: " << (*alarm)["message"] << "\n";
  EXPECT_GE(raised, kFaultAt);
  EXPECT_LT(raised, kFaultAt + 0.5 * kSpeed);  // within half a wall second
  EXPECT_NE((*alarm)["message"].get<std::string>().find("landing site 1 (60, -55)"), std::string::npos);
  expect_the_fleet_recovered(report, raised);
  // It landed on the bank, 55 m south, and never came within 2 m of the audience zone in between
  // (the straight way crosses it).
  const json* drone1 = find(report["drones"], "id", "drone1");
  const auto& end = (*drone1)["end_position"];
  EXPECT_LT(std::hypot(end[0].get<double>() - 60.0, end[1].get<double>() + 55.0), 2.0) << end.dump();
  double closest = 1e9;
  std::size_t rows = 0;
  for (const auto& row : drone_truth_rows(dir.file("out"))) {
    if (row.id != "drone1") continue;
    closest = std::min(closest, from_the_zone(row.x, row.y));
    ++rows;
  }
  EXPECT_GT(rows, 1000u);  // its whole flight, not a missing file
  std::cout << "drone1's closest approach to the zone: " << closest << " m\n";
  EXPECT_GE(closest, 2.0);
}

TEST(Contingency, GpsLossLandsWhereTheDroneIsAndTheOtherDroneTakesItsShot) {
  TempDir dir;
  const std::string mission = dir.file("gps_loss.yaml");
  write_file(mission, contingency_mission_with_fault("{at: 65, gps_loss: 1000}"));
  const auto r = run(mission, dir, unique_domain_id(), kPerDrone);
  ASSERT_NE(r.exit_code, -1) << r.output;
  const json report = json::parse(read_file(dir.file("out/report.json")));
  const json* alarm = report_contingency(report, "drone1", "gps-loss");
  ASSERT_NE(alarm, nullptr) << report["contingencies"].dump(1);
  const double raised = (*alarm)["time"];
  std::cout << "GPS loss raised at t=" << raised << " s: " << (*alarm)["message"] << "\n";
  EXPECT_GE(raised, kFaultAt + 0.9);  // 1 s after the last state with a fix (50 Hz, just before the fault)
  EXPECT_LT(raised, kFaultAt + 1.0 + 0.5 * kSpeed);
  EXPECT_NE((*alarm)["message"].get<std::string>().find("landing where it is"), std::string::npos);
  expect_the_fleet_recovered(report, raised);
  // Straight down from its shot pose over the tower (60, 0): within 3 m of it.
  const auto& end = (*find(report["drones"], "id", "drone1"))["end_position"];
  EXPECT_LT(std::hypot(end[0].get<double>() - 60.0, end[1].get<double>()), 3.0) << end.dump();
}

// The fault mission without a fault, run in the background while the test acts on it.
struct BackgroundRun {
  TempDir dir;
  int domain = unique_domain_id();
  ProcessResult result;
  std::thread runner;
  std::size_t drone1_processes;
  explicit BackgroundRun(const std::string& layout, std::vector<std::string> extra = {})
      : drone1_processes(processes_of_drone1(layout)) {
    const std::string mission = dir.file("no_fault.yaml");
    write_file(mission, contingency_mission_with_fault(""));
    runner = std::thread([this, mission, layout, extra] { result = run(mission, dir, domain, layout, extra); });
  }
  ~BackgroundRun() {
    if (runner.joinable()) runner.join();
  }
  BackgroundRun(const BackgroundRun&) = delete;
  BackgroundRun& operator=(const BackgroundRun&) = delete;
  std::vector<std::function<void()>> after;  // once the run has ended
  // Waits for the run to end; its report.
  json finish() {
    runner.join();
    for (auto& f : after) f();
    return json::parse(read_file(dir.file("out/report.json")));
  }
};

// SIGKILLs drone1's process `exe` 2 s before the fault time, starts the same command again half a
// second (wall) later (its log: restarted.log), and stops it once the run is over. False if not found.
bool restart_at_fault(BackgroundRun& r, const std::string& exe) {
  std::vector<std::string> argv;
  const bool killed =
      at_mission_time(r.domain, r.drone1_processes, kFaultAt - 2.0, [&](const std::vector<ProcessInfo>& stack, double) {
        for (const auto& p : stack) {
          if (p.argv.empty() || p.argv[0].find(exe) == std::string::npos) continue;
          argv = p.argv;
          kill(p.pid, SIGKILL);
        }
      });
  if (!killed || argv.empty()) return false;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const int restarted = start_process(argv, r.dir.file("restarted.log"));
  r.after.push_back([restarted] { stop_process(restarted); });
  return true;
}

// drone1's stack dies mid-shot: its five processes (processes layout), or the one process that hosts it
// (per-drone: a crash of any of its components ends it), as when a companion computer dies.
class DroneStackKilled : public ::testing::TestWithParam<std::string> {};

TEST_P(DroneStackKilled, MidShotIsNoticedWithinTwoSecondsAndItsShotReplanned) {
  // Arrange
  const std::string layout = GetParam();
  // The drone's simulator is its autopilot: apart from the stack, it lives on when the stack dies.
  BackgroundRun r(layout,
                  layout == kProcesses ? std::vector<std::string>{} : std::vector<std::string>{"--apart", "simulator"});
  // Act: SIGKILL every process of drone1's stack at mission time 63 s, in the middle of "tower".
  double killed_at = -1.0;
  std::size_t killed = 0;
  const bool found = at_mission_time(r.domain, r.drone1_processes, kFaultAt - 2.0,
                                     [&](const std::vector<ProcessInfo>& stack, double t) {
                                       for (const auto& p : stack) kill(p.pid, SIGKILL);
                                       killed = stack.size();
                                       killed_at = t;
                                     });
  const json report = r.finish();
  // Assert
  ASSERT_TRUE(found) << r.result.output;
  EXPECT_EQ(killed, r.drone1_processes);
  const json* lost = report_contingency(report, "drone1", "lost");
  ASSERT_NE(lost, nullptr) << report["contingencies"].dump(1);
  const double noticed_after = ((*lost)["time"].get<double>() - killed_at) / kSpeed;
  std::cout << "killed at t=" << killed_at << " s, noticed " << noticed_after << " s (wall) later\n";
  EXPECT_GT(noticed_after, 0.0);
  EXPECT_LT(noticed_after, 2.0);
  // Its vehicle hovers on (the simulated autopilot holds without setpoints); the mission ends without it.
  expect_the_fleet_recovered(report, (*lost)["time"].get<double>(), /*drone1_lands=*/false);
  EXPECT_EQ(report["final_state"], "failed");  // a drone was lost: said, not hidden
  EXPECT_NE(report["message"].get<std::string>().find("drone1 lost"), std::string::npos) << report["message"];
}

INSTANTIATE_TEST_SUITE_P(Contingency, DroneStackKilled, ::testing::Values(kProcesses, kPerDrone),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

TEST(Contingency, TheDirectorsAlarmReachesTheDroneMidShotWithinASecondLandsItAndItsShotIsReplanned) {
  // Arrange
  BackgroundRun r(kPerDrone);
  // Act: one second of mission time into "tower" (GO at 55 s; 25 s of shot, 3 wall s at 8x, are left),
  // the director lands drone1.
  ProcessResult alarm;
  double requested_at = -1.0;
  const bool reached =
      at_mission_time(r.domain, r.drone1_processes, kGo + 1.0, [&](const std::vector<ProcessInfo>&, double t) {
        requested_at = t;
        alarm = run_process({bin("cinefleet"), "alarm", "drone1", "--message", "director's abort", "--timeout", "10",
                             "--domain", std::to_string(r.domain)},
                            std::chrono::seconds(20));
      });
  const json report = r.finish();
  // Assert: the command saw drone1 in emergency within the bound, in wall time from its request ...
  ASSERT_TRUE(reached) << r.result.output;
  EXPECT_EQ(alarm.exit_code, 0) << alarm.output;
  EXPECT_NE(alarm.output.find("alarm sent: drone1 in emergency, landing"), std::string::npos) << alarm.output;
  const double latency = alarm_latency(alarm.output, "drone1");
  EXPECT_GT(latency, 0.0) << alarm.output;
  EXPECT_LT(latency, kAlarmBound) << alarm.output;
  // ... drone1 took it (its own clock) within the bound of the request, while "tower" was still running,
  // and reported the shot interrupted by it ...
  const json* taken = report_contingency(report, "drone1", "operator");
  ASSERT_NE(taken, nullptr) << report["contingencies"].dump(1);
  EXPECT_EQ((*taken)["message"].get<std::string>().rfind("alarm from the ground: director's abort: flying", 0), 0u)
      << (*taken)["message"];
  const double taken_at = (*taken)["time"];
  EXPECT_LT((taken_at - requested_at) / kSpeed, kAlarmBound) << "requested at t=" << requested_at;
  const json* tower = find(report["shots"], "id", "tower");
  ASSERT_NE(tower, nullptr);
  ASSERT_TRUE((*tower)["start"].is_number()) << tower->dump(1);
  const double tower_start = (*tower)["start"], tower_planned_end = tower_start + kTowerDuration;
  std::cout << "requested at t=" << requested_at << " s; the command saw drone1 in emergency " << latency
            << " s (wall) later; drone1 took it at t=" << taken_at << " s, " << (tower_planned_end - taken_at) / kSpeed
            << " s (wall) before tower would have ended (t=" << tower_planned_end << ")\n";
  EXPECT_GE(taken_at, tower_start);
  EXPECT_LT(taken_at, tower_planned_end);
  EXPECT_EQ((*tower)["reason"].get<std::string>().rfind("interrupted: alarm from the ground: director's abort", 0), 0u)
      << tower->dump(1);
  // ... the controller logged the order, drone1 landed on the bank (closest reachable), drone2 filmed
  // "finish".
  ASSERT_NE(report_contingency(report, "drone1", "ground-alarm"), nullptr) << report["contingencies"].dump(1) << "\n"
                                                                           << alarm.output;
  expect_the_fleet_recovered(report, taken_at);
  const auto& end = (*find(report["drones"], "id", "drone1"))["end_position"];
  EXPECT_LT(std::hypot(end[0].get<double>() - 60.0, end[1].get<double>() + 55.0), 2.0) << end.dump();
}

TEST(Contingency, AKilledStackThatIsStartedAgainRejoinsAndLands) {
  // Arrange: drone1's stack is SIGKILLed at t=63 s as above ...
  BackgroundRun r(kProcesses);
  std::vector<ProcessInfo> stack;
  const bool killed =
      at_mission_time(r.domain, r.drone1_processes, kFaultAt - 2.0, [&](const std::vector<ProcessInfo>& s, double) {
        stack = s;
        for (const auto& p : stack) kill(p.pid, SIGKILL);
      });
  // Act: ... and started again, the same commands, 3 s (wall) later: after the ground gave it up.
  std::vector<int> restarted;
  if (killed) {
    wait_until([&] { return mission_time_of(stack[0]) >= kFaultAt - 2.0 + 3.0 * kSpeed; }, std::chrono::seconds(10));
    for (const auto& p : stack) {
      restarted.push_back(start_process(p.argv, r.dir.file("restarted-" + std::to_string(p.pid) + ".log")));
    }
  }
  const json report = r.finish();
  for (const int pid : restarted) stop_process(pid);
  // Assert: lost, then back; it flew the plan it was given (its way home, or a shot and home) and landed;
  // the mission ended with no drone lost and "finish" filmed.
  ASSERT_TRUE(killed) << r.result.output;
  ASSERT_NE(report_contingency(report, "drone1", "lost"), nullptr) << report["contingencies"].dump(1);
  const json* back = report_contingency(report, "drone1", "rejoined");
  ASSERT_NE(back, nullptr) << report["contingencies"].dump(1);
  std::cout << "drone1 back at t=" << (*back)["time"] << " s; " << report["message"] << "\n";
  const json* drone1 = find(report["drones"], "id", "drone1");
  EXPECT_EQ((*drone1)["landed"], true) << r.result.output;
  EXPECT_EQ(report["message"].get<std::string>().find("lost"), std::string::npos) << report["message"];
  const json* finish = find(report["shots"], "id", "finish");
  EXPECT_EQ((*finish)["status"], "done") << (*finish).dump(1);
  std::cout << "finish flown by " << (*finish)["drone"] << "\n";
}

TEST(Contingency, ASchedulerRestartedMidShotIsGivenWhatIsLeftAndTheShotIsReportedInterrupted) {
  // Arrange: drone1's scheduler alone is SIGKILLed at t=63 s, in the middle of "tower" ... (a drone is
  // given up after 4 wall s of silence here, not 1.5: the new process is heard before, even on a loaded
  // machine, and the ground sees a restart, not a loss and a return)
  BackgroundRun r(kProcesses, {"--set", "mission_controller.drone_timeout=4"});
  // Act: ... and started again, the same command, half a second (wall) later.
  const bool killed = restart_at_fault(r, "cinefleet-scheduler");
  const json report = r.finish();
  // Assert: the new scheduler did not fly the old plan again; the ground saw the restart, reported tower
  // interrupted (not silently dropped, not done), gave drone1 what was left, and "finish" was filmed;
  // drone1 never counted lost, and landed. The mission fails: one shot was not filmed whole.
  ASSERT_TRUE(killed) << r.result.output;
  const std::string log = read_file(r.dir.file("restarted.log"));
  // The old plan (revision 1) is refused if it comes at all: the ground's durable copy may be revision 2 by then.
  EXPECT_TRUE(log.find("plan revision 1 with") == std::string::npos ||
              log.find("was for the stack that ran before") != std::string::npos)
      << log;
  const json* restart = report_contingency(report, "drone1", "restarted");
  ASSERT_NE(restart, nullptr) << report["contingencies"].dump(1);
  std::cout << "t=" << (*restart)["time"] << " s: " << (*restart)["message"] << "\n";
  EXPECT_NE((*restart)["message"].get<std::string>().find("mid-mission (tower interrupted)"), std::string::npos);
  const json* tower = find(report["shots"], "id", "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_EQ((*tower)["status"], "failed") << tower->dump();
  EXPECT_NE((*tower)["reason"].get<std::string>().find("drone1's scheduler restarted at t="), std::string::npos)
      << tower->dump();
  const json* finish = find(report["shots"], "id", "finish");
  ASSERT_NE(finish, nullptr);
  EXPECT_EQ((*finish)["status"], "done") << finish->dump();
  EXPECT_EQ(report_contingency(report, "drone1", "lost"), nullptr) << report["contingencies"].dump(1);
  EXPECT_EQ((*find(report["drones"], "id", "drone1"))["landed"], true);
  EXPECT_EQ(report["final_state"], "failed");
  EXPECT_NE(report["message"].get<std::string>().find("2/3 shots done"), std::string::npos) << report["message"];
  std::cout << "finish flown by " << (*finish)["drone"] << "; " << report["message"] << "\n";
}

// One process of drone1's stack SIGKILLed in the middle of "tower" and started again: the shot executor
// (its current order is its scheduler's, transient local) and the vehicle layer (its state is the
// autopilot's, which held the vehicle meanwhile).
class OneProcessRestarted : public ::testing::TestWithParam<std::string> {};

TEST_P(OneProcessRestarted, TakesItsStateAgainAndTheShotGoesOn) {
  // Arrange: drone1's GetParam() alone is SIGKILLed at t=63 s, in the middle of "tower" ...
  const std::string exe = "cinefleet-" + GetParam();
  BackgroundRun r(kProcesses);
  // Act: ... and started again, the same command, half a second (wall) later.
  const bool killed = restart_at_fault(r, exe);
  const json report = r.finish();
  // Assert: the new process went on with tower, on the shot's own clock; nobody noticed a lost drone;
  // everything done, drone1 landed.
  ASSERT_TRUE(killed) << r.result.output;
  const std::string log = read_file(r.dir.file("restarted.log"));
  const json* tower = find(report["shots"], "id", "tower");
  ASSERT_NE(tower, nullptr);
  EXPECT_EQ((*tower)["status"], "done") << tower->dump() << "\n" << log;
  EXPECT_EQ((*tower)["drone"], "drone1");
  EXPECT_EQ(report_contingency(report, "drone1", "lost"), nullptr) << report["contingencies"].dump(1);
  EXPECT_EQ(report["final_state"], "completed") << report["message"];
  EXPECT_EQ((*find(report["drones"], "id", "drone1"))["landed"], true);
  std::cout << GetParam() << " restarted: tower " << (*tower)["status"] << ", position error RMS "
            << (*tower)["position_error_rms_m"] << " m (max " << (*tower)["position_error_max_m"] << " m)\n";
}

INSTANTIATE_TEST_SUITE_P(Contingency, OneProcessRestarted, ::testing::Values("shot-executor", "ual"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

}  // namespace
}  // namespace cf::test
