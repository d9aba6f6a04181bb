#include "cf/components/endpoints.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <set>
#include <thread>

#include "cf/components/convert.hpp"
#include "cf/test/support.hpp"

namespace cf {
namespace {

TEST(Endpoints, ValidSamplesReachTheHandlerAndMalformedOnesAreCountedAndDropped) {
  // Arrange: one participant, a writer and a validating reader on drone d1's fleet state.
  auto participant = Participant::create({test::unique_domain_id(), "endpoints-test", "", "cinefleet_participant"});
  ASSERT_TRUE(participant.ok()) << participant.error().message;
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  std::vector<double> got;
  Reader<msg::DroneState> reader(
      **participant, topics::fleet_state.on("d1"), loop, [&](const msg::DroneState& s) { got.push_back(s.stamp()); },
      [](const msg::DroneState& s) { return convert::check(s); });
  Writer<msg::DroneState> writer(**participant, topics::fleet_state.on("d1"));
  ASSERT_TRUE(reader.status().ok() && writer.status().ok());
  ASSERT_TRUE(test::wait_until([&] { return writer.matched() > 0; }, std::chrono::seconds(5)));

  // Act: one good sample, one with a NaN position, another good one.
  msg::DroneState good;
  good.drone_id("d1");
  good.stamp(1);
  msg::DroneState bad = good;
  bad.stamp(2);
  bad.position().x(std::numeric_limits<double>::quiet_NaN());
  msg::DroneState good2 = good;
  good2.stamp(3);
  writer.write(good);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  writer.write(bad);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  writer.write(good2);
  loop.at(0.5, [&] { loop.stop(); });
  loop.run();

  // Assert
  EXPECT_EQ(got, (std::vector<double>{1, 3}));
  EXPECT_EQ(reader.dropped(), 1u);
  EXPECT_EQ(reader.received(), 3u);
}

TEST(Endpoints, ANewestOnlyReaderHandsTheLatestOfABacklogAndIgnoresOthersSamples) {
  // Arrange: a newest-only reader for drone d1's samples; the loop is not running (busy elsewhere).
  auto participant = Participant::create({test::unique_domain_id(), "endpoints-test", "", "cinefleet_participant"});
  ASSERT_TRUE(participant.ok()) << participant.error().message;
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  std::vector<double> handled;
  Reader<msg::DroneState> reader(
      **participant, topics::fleet_state.on_any_vehicle(), loop,
      [&](const msg::DroneState& s) { handled.push_back(s.stamp()); },
      ReaderOptions<msg::DroneState>{[](const msg::DroneState& s) { return convert::check(s); },
                                     [](const msg::DroneState& s) { return s.drone_id() == "d1"; }, true});
  Writer<msg::DroneState> writer(**participant, topics::fleet_state.on("d1"));
  Writer<msg::DroneState> other(**participant, topics::fleet_state.on("d2"));
  ASSERT_TRUE(test::wait_until([&] { return writer.matched() > 0 && other.matched() > 0; }, std::chrono::seconds(5)));

  // Act: ten samples of d1, then one of d2, all before the loop runs; then a last d1 after it ran.
  msg::DroneState s;
  for (int i = 1; i <= 10; ++i) {
    s.drone_id("d1");
    s.stamp(i);
    writer.write(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  s.drone_id("d2");
  s.stamp(99);
  other.write(s);
  ASSERT_TRUE(test::wait_until([&] { return reader.received() == 11; }, std::chrono::seconds(5)));
  loop.at(0.2, [&] {
    s.drone_id("d1");
    s.stamp(11);
    writer.write(s);
  });
  loop.at(0.6, [&] { loop.stop(); });
  loop.run();

  // Assert: the newest of the backlog (10), then 11; d2's sample neither handled nor in d1's place.
  EXPECT_EQ(handled, (std::vector<double>{10, 11}));
  EXPECT_EQ(reader.skipped(), 9u);
  EXPECT_EQ(reader.dropped(), 0u);
}

}  // namespace
}  // namespace cf

namespace cf {
namespace {

TEST(Endpoints, KeyedStateTopicKeepsManyMoreThanTenInstances) {
  // Fast DDS defaults max_instances to 10; the profiles must lift it (12 action statuses were lost once).
  auto participant = Participant::create({test::unique_domain_id(), "instances-test", "", "cinefleet_participant"});
  ASSERT_TRUE(participant.ok()) << participant.error().message;
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  Writer<msg::ActionStatus> writer(**participant, topics::action_status.on("a"));
  for (std::uint32_t i = 0; i < 50; ++i) {
    msg::ActionStatus s;
    s.drone_id("a");
    s.action_index(i);
    writer.write(s);
  }
  // A late joiner (transient local) must get every instance.
  std::set<std::uint32_t> got;
  Reader<msg::ActionStatus> reader(**participant, topics::action_status.on("a"), loop,
                                   [&](const msg::ActionStatus& s) { got.insert(s.action_index()); });
  loop.every(0.05, [&] {
    if (got.size() == 50) loop.stop();
  });
  loop.at(5.0, [&] { loop.stop(); });
  loop.run();
  EXPECT_EQ(got.size(), 50u);
}

TEST(Endpoints, AnOnBoardStreamReachesOnlyItsOwnDronesProcessesAndObservers) {
  // Arrange: drone d1's vehicle state written on board d1; readers on board d1, on board d2, on board
  // d1 and d2 (a simulator serving both) and on board any drone (the CLI's echo); all on one domain.
  const int domain = test::unique_domain_id();
  auto writer_side = Participant::create({domain, "d1-ual", "", "cinefleet_participant"});
  auto reader_side = Participant::create({domain, "readers", "", "cinefleet_participant"});
  ASSERT_TRUE(writer_side.ok() && reader_side.ok());
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  std::map<std::string, int> got;
  auto count = [&](const std::string& who) { return [&got, who](const msg::DroneState&) { ++got[who]; }; };
  Reader<msg::DroneState> own(**reader_side, topics::vehicle_state.on("d1"), loop, count("d1"));
  Reader<msg::DroneState> other(**reader_side, topics::vehicle_state.on("d2"), loop, count("d2"));
  Reader<msg::DroneState> both(**reader_side, topics::vehicle_state.on(std::vector<std::string>{"d2", "d1"}), loop,
                               count("d1+d2"));
  Reader<msg::DroneState> any(**reader_side, topics::vehicle_state.on_any_vehicle(), loop, count("any"));
  Writer<msg::DroneState> writer(**writer_side, topics::vehicle_state.on("d1"));
  ASSERT_TRUE(own.status().ok() && other.status().ok() && both.status().ok() && any.status().ok() &&
              writer.status().ok());
  ASSERT_TRUE(test::wait_until(
      [&] { return writer.matched() == 3 && own.matched() == 1 && both.matched() == 1 && any.matched() == 1; },
      std::chrono::seconds(5)))
      << writer.matched();

  // Act
  msg::DroneState s;
  s.drone_id("d1");
  for (int i = 0; i < 5; ++i) {
    writer.write(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  loop.at(0.5, [&] { loop.stop(); });
  loop.run();

  // Assert
  EXPECT_EQ(got["d1"], 5);
  EXPECT_EQ(got["d2"], 0);
  EXPECT_EQ(got["d1+d2"], 5);
  EXPECT_EQ(got["any"], 5);
  EXPECT_EQ(other.matched(), 0);
}

TEST(Endpoints, AnOnBoardTopicWithoutItsDroneAndAFleetTopicWithOneAreRefusedByName) {
  // Arrange
  auto participant = Participant::create({test::unique_domain_id(), "endpoints-test", "", "cinefleet_participant"});
  ASSERT_TRUE(participant.ok());
  // Act
  Writer<msg::DroneState> no_drone(**participant, topics::vehicle_state);
  Writer<msg::Plan> fleet_on_drone(**participant, topics::plan.on("d1"));
  // Assert
  ASSERT_FALSE(no_drone.status().ok());
  EXPECT_EQ(no_drone.status().error().message,
            "onboard/vehicle_state is on board one drone: its endpoint must name the drone (topic.on(id))");
  ASSERT_FALSE(fleet_on_drone.status().ok());
  EXPECT_EQ(fleet_on_drone.status().error().message, "cinefleet/plan is a fleet topic: it has no drone partition");
}

TEST(Endpoints, ASampleNamingAnotherDroneThanItsWritersPartitionIsDroppedAndCounted) {
  // Arrange: drone d1's process writes fleet state in d1's partition; the ground reads every drone's.
  const int domain = test::unique_domain_id();
  auto d1 = Participant::create({domain, "d1-ual", "", "cinefleet_participant"});
  auto ground = Participant::create({domain, "ground", "", "cinefleet_participant"});
  ASSERT_TRUE(d1.ok() && ground.ok());
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  std::vector<std::string> handled;
  Reader<msg::DroneState> reader(**ground, topics::fleet_state.on_any_vehicle(), loop,
                                 [&](const msg::DroneState& s) { handled.push_back(s.drone_id()); });
  Writer<msg::DroneState> writer(**d1, topics::fleet_state.on("d1"));
  ASSERT_TRUE(
      test::wait_until([&] { return writer.matched() == 1 && reader.matched() == 1; }, std::chrono::seconds(5)));
  // Act: its own state, then a state that claims to be d2's, then its own again.
  msg::DroneState s;
  for (const std::string id : {"d1", "d2", "d1"}) {
    s.drone_id(id);
    writer.write(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  loop.at(0.5, [&] { loop.stop(); });
  loop.run();
  // Assert
  EXPECT_EQ(handled, (std::vector<std::string>{"d1", "d1"}));
  EXPECT_EQ(reader.received(), 3u);
  EXPECT_EQ(reader.dropped(), 1u);
}

}  // namespace
}  // namespace cf
