// A fault: events that come twice and out of order. A second sender of cinefleet/event (as a
// restarted or backup ground station would be) sends LATER before GO, then each again with other
// times. Each event must trigger once, at the time of the copy that came first, and an event that came
// early must wait for the action that needs it.
#include <gtest/gtest.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "cf/components/endpoints.hpp"
#include "cf/test/background_mission.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

constexpr double kSpeed = 4.0;

msg::Event event(const std::string& id, double time) {
  msg::Event e;
  e.event_id(id);
  e.mission_id("link-outage");
  e.time(time);
  e.source(msg::EVENT_MANUAL);
  return e;
}

TEST(EventDelivery, EachEventTriggersOnceAtItsFirstTimeAndOneThatCameEarlyWaitsForItsAction) {
  // Arrange: tests/missions/link_outage.yaml (GO's shots, then LATER's) with nobody raising events but
  // the test's own sender.
  BackgroundMission run(source("tests/missions/link_outage.yaml"),
                        {"--manual-events", "--speed", std::to_string(kSpeed), "--layout", "per-drone"},
                        std::chrono::seconds(90));
  const int domain = run.domain();
  auto participant = Participant::create({domain, "second-sender", "", "cinefleet_participant"});
  ASSERT_TRUE(participant.ok()) << participant.error().message;
  Writer<msg::Event> sender(**participant, topics::event);
  ASSERT_TRUE(sender.status().ok());

  // Act: at t=10 s LATER (for t=42) and then GO (for t=22: the drones are at their starts from about
  // t=10 s, and the 12 s left are 3 wall s of slack for a loaded machine); at t=26 s GO again, for t=26;
  // at t=44 s LATER again, for t=44.
  const bool at10 =
      reach_mission_time(domain, 10.0) && wait_until([&] { return sender.matched() >= 2; }, std::chrono::seconds(5));
  sender.write(event("LATER", 42.0));
  sender.write(event("GO", 22.0));
  const bool at26 = reach_mission_time(domain, 26.0);
  sender.write(event("GO", 26.0));
  const bool at44 = reach_mission_time(domain, 44.0);
  sender.write(event("LATER", 44.0));
  const ProcessResult& result = run.finish();

  // Assert: GO's shots at 22 s, LATER's at 42 s; every shot done; each scheduler said it ignored the copies.
  ASSERT_TRUE(at10 && at26 && at44) << result.output;
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const json report = json::parse(run.out("report.json"));
  expect_shots_started_at(report, {{"hover-1", 22.0}, {"track-2", 22.0}, {"later-1", 42.0}, {"later-2", 42.0}}, 0.1);
  for (const std::string drone : {"drone1", "drone2"}) {
    const std::string log = run.out("logs/scheduler-" + drone + ".log");
    EXPECT_NE(log.find("event GO again (t=26.000"), std::string::npos) << log;
    EXPECT_NE(log.find("event LATER again (t=44.000"), std::string::npos) << log;
  }
  std::cout << "GO's shots started at " << (*report_shot(report, "hover-1"))["start"] << " and "
            << (*report_shot(report, "track-2"))["start"] << " s, LATER's at "
            << (*report_shot(report, "later-1"))["start"] << " and " << (*report_shot(report, "later-2"))["start"]
            << " s\n";
}

}  // namespace
}  // namespace cf::test
