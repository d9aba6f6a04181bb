// The system across hosts. Three hosts (the ground station and two drones), each a network
// namespace of this machine with only its own processes, linked by the link emulator as by LTE: DDS
// crosses the emulated link, nothing goes by loopback or shared memory between hosts. The hosts run with
// the deployment's own host files (deploy/hosts/*.yaml: LTE QoS, unicast discovery).
#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cf/test/emulated_network.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

const std::vector<EmulatedHost> kHosts{{"ground", "192.0.2.1"}, {"drone1", "192.0.2.11"}, {"drone2", "192.0.2.12"}};

// The LTE link: 50 ms +- 20 ms one way, 3 % loss, 5 Mbit/s each way, no multicast.
const std::vector<std::string> kLte{"--delay", "0.05", "--jitter", "0.02", "--loss",        "0.03",
                                    "--rate",  "5e6",  "--seed",   "7",    "--no-multicast"};

struct HostRun {
  std::string host;
  int pid = -1;
  int exit_code = -1;
};

// Runs `act(mission time)` calls at their mission times while the hosts run.
using Script = std::vector<std::pair<double, std::function<void()>>>;

// Starts `cinefleet run --host H` in every host's namespace with one domain and epoch (real time); plays
// the script; waits for all.
std::vector<HostRun> run_on_every_host(const EmulatedNetwork& net, const std::string& mission, const TempDir& dir,
                                       std::chrono::seconds timeout, const Script& script = {}) {
  const int domain = unique_domain_id();
  // Discovery across a 50 ms link: give the 14 processes 4 s to find each other.
  const auto epoch_time = std::chrono::system_clock::now() + std::chrono::seconds(4);
  const auto epoch = std::chrono::duration_cast<std::chrono::nanoseconds>(epoch_time.time_since_epoch()).count();
  std::vector<HostRun> runs;
  for (const auto& h : kHosts) {
    const std::vector<std::string> argv{bin("cinefleet"), "run",
                                        "--no-record",    mission,
                                        "--host",         h.name,
                                        "--host-file",    source("deploy/hosts/" + h.name + ".yaml"),
                                        "--domain",       std::to_string(domain),
                                        "--epoch-ns",     std::to_string(epoch),
                                        "--out",          dir.file("out"),
                                        "--timeout",      "400"};
    runs.push_back({h.name, start_process(net.in(h.name, argv), dir.file(h.name + ".log"))});
  }
  for (const auto& [t, act] : script) {
    std::this_thread::sleep_until(
        epoch_time + std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(t)));
    act();
  }
  for (auto& r : runs) r.exit_code = wait_process(r.pid, timeout);
  return runs;
}

// Bytes per second one host sent into and received from the link.
std::pair<double, double> rates(const json& stats, const std::string& host) {
  const double s = stats["seconds"];
  return {stats["hosts"][host]["sent_bytes"].get<double>() / s,
          stats["hosts"][host]["received_bytes"].get<double>() / s};
}

TEST(MultiHost, ParkourCompletesAcrossThreeHostsOverALossyLateLteLink) {
  // Arrange
  TempDir dir;
  EmulatedNetwork net(kHosts, kLte, dir);
  if (!net.why_not().empty()) GTEST_SKIP() << net.why_not();

  // Act: the whole mission in real time (the link's delays are real time too).
  const auto runs = run_on_every_host(net, source("missions/parkour.yaml"), dir, std::chrono::seconds(300));
  const json stats = json::parse(net.stop());
  // The ground's report was written while the drone hosts still flushed their truth: rebuild it.
  const auto rebuilt = run_process({bin("cinefleet"), "report", source("missions/parkour.yaml"), dir.file("out")},
                                   std::chrono::seconds(60));

  // Assert
  for (const auto& r : runs) {
    EXPECT_EQ(r.exit_code, 0) << r.host << ":\n" << read_file(dir.file(r.host + ".log"));
  }
  ASSERT_EQ(rebuilt.exit_code, 0) << rebuilt.output;
  const json report = json::parse(read_file(dir.file("out/report.json")));
  EXPECT_EQ(report["final_state"], "completed") << report["message"];
  for (const auto& shot : report["shots"]) EXPECT_EQ(shot["status"], "done") << shot.dump();
  const double skew = report["event_start_skew_ms"]["START_RACE"];
  std::cout << "START_RACE shot starts " << skew << " ms apart\n";
  EXPECT_LT(skew, 20.0);
  for (const auto& h : kHosts) {
    const auto [sent, received] = rates(stats, h.name);
    std::cout << h.name << ": sends " << sent << " B/s, receives " << received << " B/s; lost "
              << stats["hosts"][h.name]["lost"] << " packets\n";
    // On-board streams stay on board, and discovery goes through the ground's server: a drone's link
    // carries its telemetry and statuses (10 kB/s measured; announcements to every peer cost 60 kB/s).
    // The ground also serves discovery to every host (18-20 kB/s measured).
    const double budget = h.name == "ground" ? 40000.0 : 20000.0;
    EXPECT_LT(sent, budget) << h.name;
    EXPECT_LT(received, budget + 5000.0) << h.name;
    EXPECT_GT(stats["hosts"][h.name]["lost"].get<int>(), 0) << h.name << ": the link was not lossy";
  }
  std::cout << "link: " << stats.dump() << "\n";
}

TEST(MultiHost, ATenSecondOutageOfTheGroundsLinkKeepsTheShotsAndDeliversItsEventLate) {
  // Arrange: tests/missions/link_outage.yaml over the LTE link.
  TempDir dir;
  EmulatedNetwork net(kHosts, kLte, dir);
  if (!net.why_not().empty()) GTEST_SKIP() << net.why_not();
  const std::string mission = source("tests/missions/link_outage.yaml");

  // Act: every link down from t=26 to t=36 s: GO's shots (16-31 s) are flying, LATER (34 s) is raised.
  const auto runs = run_on_every_host(net, mission, dir, std::chrono::seconds(200),
                                      {{26.0, [&] { net.control("down"); }}, {36.0, [&] { net.control("up"); }}});
  const json stats = json::parse(net.stop());
  const auto rebuilt = run_process({bin("cinefleet"), "report", mission, dir.file("out")}, std::chrono::seconds(60));

  // Assert: nothing lost; the ground saw its link go and come back and gave no drone up; each drone
  // flew on (its link-loss policy: continue); the LATER shots started late, saying so.
  for (const auto& r : runs) EXPECT_EQ(r.exit_code, 0) << r.host << ":\n" << read_file(dir.file(r.host + ".log"));
  ASSERT_EQ(rebuilt.exit_code, 0) << rebuilt.output;
  const json report = json::parse(read_file(dir.file("out/report.json")));
  EXPECT_EQ(report["final_state"], "completed") << report["message"];
  EXPECT_GT(stats["hosts"]["drone1"]["lost_outage"].get<int>(), 0) << stats.dump();
  ASSERT_NE(report_contingency(report, "", "link-down"), nullptr) << report["contingencies"].dump(1);
  ASSERT_NE(report_contingency(report, "", "link-up"), nullptr) << report["contingencies"].dump(1);
  for (const std::string drone : {"drone1", "drone2"}) {
    EXPECT_EQ(report_contingency(report, drone, "lost"), nullptr) << report["contingencies"].dump(1);
    const json* alarm = report_contingency(report, drone, "link-loss");
    ASSERT_NE(alarm, nullptr) << drone << ": " << report["contingencies"].dump(1);
    EXPECT_NE((*alarm)["message"].get<std::string>().find("the plan goes on"), std::string::npos) << (*alarm);
  }
  std::cout << "contingencies: " << report["contingencies"].dump() << "\n";
  for (const auto& shot : report["shots"]) {
    EXPECT_EQ(shot["status"], "done") << shot.dump();
    if (shot["id"].get<std::string>().rfind("later", 0) != 0) continue;
    std::cout << shot["id"] << " started " << shot["lateness_s"] << " s late: " << shot["reason"] << "\n";
    EXPECT_GE(shot["lateness_s"].get<double>(), 1.5) << shot.dump();
    EXPECT_NE(shot["reason"].get<std::string>().find("event arrived late"), std::string::npos) << shot.dump();
  }
}

}  // namespace
}  // namespace cf::test
