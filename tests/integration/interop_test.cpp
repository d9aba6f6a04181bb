// Another vendor's DDS on cinefleet's topics. cinefleet-cyclone-peer (tests/tools/cyclone_peer,
// Eclipse Cyclone DDS with types idlc generated from idl/) reads drone1's telemetry from its partition
// and raises the mission's events on cinefleet/event; nobody else raises them (--manual-events), so the
// drones' shots start when, and only because, the Cyclone program said.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cf/test/background_mission.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

TEST(Interop, ACycloneDdsProgramReadsADronesStateAndRaisesTheEventsTheShotsStartOn) {
  // Arrange: tests/missions/link_outage.yaml at 4x (drone1's home (12, -12); GO's shots, then LATER's),
  // each drone's stack composed in one process: on the wire it is the same set of topics.
  BackgroundMission run(source("tests/missions/link_outage.yaml"),
                        {"--manual-events", "--speed", "4", "--layout", "per-drone"});

  // Act: at drone1's t=10 s the peer raises GO for t=16 and LATER for t=36, then reads on until drone1
  // has landed.
  const auto peer = run_process({bin("cinefleet-cyclone-peer"), "--domain", std::to_string(run.domain()), "--drone",
                                 "drone1", "--mission-id", "link-outage", "--send-at", "10", "--event", "GO=16",
                                 "--event", "LATER=36", "--readers", "2", "--timeout", "100"},
                                std::chrono::seconds(110));
  const ProcessResult& ran = run.finish();

  // Assert: Fast DDS -> Cyclone: every field of drone1's state decoded (its name, home, the origin's
  // latitude, take-off to landing in order); Cyclone -> Fast DDS: both schedulers took the events, and
  // the shots started at their times.
  ASSERT_EQ(peer.exit_code, 0) << peer.output << "\n" << ran.output;
  const json seen = json::parse(last_json_line(peer.output));
  std::cout << "cyclone read " << seen["states"] << " states of drone1, " << seen["event_readers"]
            << " event readers matched its writer\n";
  EXPECT_GT(seen["states"].get<int>(), 200) << seen.dump();
  EXPECT_EQ(seen["foreign"], 0) << seen.dump();
  EXPECT_EQ(seen["out_of_order"], 0) << seen.dump();
  const json& first = seen["first"];
  EXPECT_EQ(first["drone_id"], "drone1");
  EXPECT_LT(std::hypot(first["position"][0].get<double>() - 12.0, first["position"][1].get<double>() + 12.0), 0.5)
      << first.dump();
  EXPECT_NEAR(first["geo"][0].get<double>(), 37.4106 - 12.0 / 111000.0, 1e-5) << first.dump();
  EXPECT_GT(seen["max_altitude"].get<double>(), 7.0) << seen.dump();
  const auto& states = seen["flight_states"];
  ASSERT_GE(states.size(), 4u) << seen.dump();
  EXPECT_EQ(json(std::vector<json>(states.end() - 4, states.end())),
            json::parse(R"(["taking-off", "flying", "landing", "landed-disarmed"])"))
      << seen.dump();
  EXPECT_GE(seen["event_readers"].get<int>(), 2) << seen.dump();
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  const json report = json::parse(run.out("report.json"));
  EXPECT_EQ(report["final_state"], "completed") << report["message"];
  expect_shots_started_at(report, {{"hover-1", 16.0}, {"track-2", 16.0}, {"later-1", 36.0}, {"later-2", 36.0}}, 0.1);
  for (const std::string drone : {"drone1", "drone2"}) {
    const std::string log = run.out("logs/scheduler-" + drone + ".log");
    EXPECT_NE(log.find("event GO at t=16.000"), std::string::npos) << log;
    EXPECT_NE(log.find("event LATER at t=36.000"), std::string::npos) << log;
  }
}

}  // namespace
}  // namespace cf::test
