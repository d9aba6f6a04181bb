// A fault: the ground station killed mid-mission and started again. The three hosts of a
// deployment (`cinefleet run --host ground|drone1|drone2`) on this machine's loopback: the ground host's
// every process is SIGKILLed while both drones fly their GO shots, and the same command is started
// again. The drones fly on; the new ground takes the mission up from what they say, re-plans nothing,
// sends no plan, and raises LATER at its time.
#include <gtest/gtest.h>
#include <signal.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cf/test/emulated_network.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

constexpr double kSpeed = 4.0;

std::vector<std::string> host_run(const std::string& host, const std::string& mission, int domain, std::int64_t epoch,
                                  const TempDir& dir) {
  return {bin("cinefleet"), "run",
          "--no-record",    mission,
          "--host",         host,
          "--domain",       std::to_string(domain),
          "--epoch-ns",     std::to_string(epoch),
          "--speed",        std::to_string(kSpeed),
          "--out",          dir.file("out"),
          "--timeout",      "200"};
}

// Waits until the run's mission time reaches `t` (false if it never does).
bool wait_for_mission_time(std::int64_t epoch, double t) {
  const auto at =
      std::chrono::system_clock::time_point(std::chrono::nanoseconds(epoch)) +
      std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(t / kSpeed));
  if (at < std::chrono::system_clock::now()) return false;
  std::this_thread::sleep_until(at);
  return true;
}

// SIGKILLs a run and every component it started (they are its children, not its process group).
int kill_host(int run_pid, int domain) {
  int killed = 0;
  for (const auto& p : processes_with({{"--domain", std::to_string(domain)}})) {
    if (p.ppid == run_pid && kill(p.pid, SIGKILL) == 0) ++killed;
  }
  kill(run_pid, SIGKILL);
  wait_process(run_pid, std::chrono::seconds(5));
  return killed;
}

TEST(GroundStation, KilledMidMissionAndRestartedItTakesTheMissionUpFromTheDrones) {
  // Arrange: tests/missions/link_outage.yaml (GO at 16 s: shots to 31 s; LATER at 34 s), three hosts.
  TempDir dir;
  const std::string mission = source("tests/missions/link_outage.yaml");
  const int domain = unique_domain_id();
  const auto epoch = std::chrono::duration_cast<std::chrono::nanoseconds>(
                         (std::chrono::system_clock::now() + std::chrono::seconds(3)).time_since_epoch())
                         .count();
  std::map<std::string, int> pids;
  for (const std::string host : {"ground", "drone1", "drone2"}) {
    pids[host] = start_process(host_run(host, mission, domain, epoch, dir), dir.file(host + ".log"));
  }

  // Act: the ground host killed at t=22 s, mid-shot; the same command again half a second (wall) later.
  ASSERT_TRUE(wait_for_mission_time(epoch, 22.0));
  const int components = kill_host(pids["ground"], domain);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const int ground = start_process(host_run("ground", mission, domain, epoch, dir), dir.file("ground-again.log"));
  std::map<std::string, int> codes;
  for (const std::string host : {"drone1", "drone2"}) codes[host] = wait_process(pids[host], std::chrono::seconds(90));
  codes["ground"] = wait_process(ground, std::chrono::seconds(30));
  // The ground's report was written while the drone hosts still flushed their truth: rebuild it.
  const auto rebuilt = run_process({bin("cinefleet"), "report", mission, dir.file("out")}, std::chrono::seconds(60));

  // Assert: every host ended well; every shot done; the mission taken up, with GO at its first time.
  EXPECT_GE(components, 2);  // the ground's simulator and mission controller
  const std::string log = read_file(dir.file("ground-again.log"));
  for (const auto& [host, code] : codes) {
    EXPECT_EQ(code, 0) << host << ":\n" << read_file(dir.file(host == "ground" ? "ground-again.log" : host + ".log"));
  }
  ASSERT_EQ(rebuilt.exit_code, 0) << rebuilt.output;
  const json report = json::parse(read_file(dir.file("out/report.json")));
  EXPECT_EQ(report["final_state"], "completed") << report["message"];
  for (const auto& shot : report["shots"]) EXPECT_EQ(shot["status"], "done") << shot.dump();
  const json* taken = report_contingency(report, "", "ground-restarted");
  ASSERT_NE(taken, nullptr) << report["contingencies"].dump(1);
  const std::string message = (*taken)["message"];
  std::cout << "t=" << (*taken)["time"] << " s: " << message << "\n";
  EXPECT_NE(message.find("took the mission up from the drones: drone1 at action"), std::string::npos) << message;
  EXPECT_LT((*taken)["time"].get<double>(), 34.0);  // before LATER is due
  EXPECT_EQ(report_contingency(report, "", "re-planned"), nullptr) << report["contingencies"].dump(1);
  for (const std::string drone : {"drone1", "drone2"}) {
    EXPECT_EQ(report_contingency(report, drone, "lost"), nullptr) << report["contingencies"].dump(1);
    EXPECT_EQ(report_contingency(report, drone, "restarted"), nullptr) << report["contingencies"].dump(1);
  }
  // No plan sent by the new ground (the drones fly theirs), and LATER raised once, at its time.
  const auto mission_controller_log = read_file(dir.file("out/logs/mission-controller.log"));
  EXPECT_EQ(mission_controller_log.find("plan revision"), std::string::npos) << mission_controller_log;
  // GO keeps the time drone1's scheduler heard first (from the ground that was killed).
  const std::string heard = read_file(dir.file("out/logs/scheduler-drone1.log"));
  const auto go = heard.find("event GO at t=");
  ASSERT_NE(go, std::string::npos) << heard;
  const double go_time = std::stod(heard.substr(go + 14));
  const auto said = message.find("events GO (t=");
  ASSERT_NE(said, std::string::npos) << message;
  EXPECT_NEAR(std::stod(message.substr(said + 13)), go_time, 0.051) << message;  // said to 0.1 s
  int later = 0;
  for (const auto& e : report["events"]) {
    if (e["id"] == "GO") {
      EXPECT_NEAR(e["time"].get<double>(), go_time, 0.0006);  // the log's 3 decimals
    }
    if (e["id"] == "LATER") {
      ++later;
      EXPECT_NEAR(e["time"].get<double>(), 34.0, 0.5);  // the new ground's tick after expected_at
    }
  }
  EXPECT_EQ(later, 1) << report["events"].dump();
  // later-1's drone waits at its start pose: it starts at the new ground's LATER, on time.
  const json* later1 = report_shot(report, "later-1");
  ASSERT_NE(later1, nullptr);
  EXPECT_LT((*later1)["lateness_s"].get<double>(), 0.1) << later1->dump();
  std::cout << "GO at t=" << go_time << " s kept; later-1 started " << (*later1)["lateness_s"] << " s after LATER\n";
}

}  // namespace
}  // namespace cf::test
