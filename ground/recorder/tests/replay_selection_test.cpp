// Which channels `cinefleet replay` publishes, and when.
#include "cf/recorder/replay_selection.hpp"

#include <gtest/gtest.h>

namespace cf::recorder {
namespace {

mcap::Channel dds_channel(std::uint16_t id, const std::string& topic, const std::string& partition) {
  mcap::Channel c{id, 1, "", "cdr", {{"dds_topic", topic}, {"dds_type", "cinefleet::msg::DroneState"}}};
  c.topic = partition.empty() ? "/" + topic : "/" + partition.substr(partition.rfind('.') + 1) + "/" + topic;
  if (!partition.empty()) c.metadata["dds_partition"] = partition;
  return c;
}

std::vector<mcap::Channel> recording_channels() {
  return {dds_channel(1, "cinefleet/fleet_state", "cinefleet.vehicle.drone1"),
          dds_channel(2, "onboard/vehicle_state", "cinefleet.vehicle.drone1"),
          dds_channel(3, "onboard/vehicle_state", "cinefleet.vehicle.drone2"), dds_channel(4, "cinefleet/plan", ""),
          mcap::Channel{5, 2, "/foxglove/scene", "json", {{"derived", "cinefleet recorder"}}}};
}

std::vector<std::uint16_t> ids(const std::vector<ReplayChannel>& cs) {
  std::vector<std::uint16_t> out;
  for (const auto& c : cs) out.push_back(c.channel_id);
  return out;
}

TEST(ReplaySelection, EveryDdsChannelWithoutPatternsAndNeverADerivedOne) {
  const auto chosen = replay_channels(recording_channels(), {});

  EXPECT_EQ(ids(chosen), (std::vector<std::uint16_t>{1, 2, 3, 4}));
  EXPECT_EQ(chosen[1].dds_topic, "onboard/vehicle_state");
  EXPECT_EQ(chosen[1].partition, "cinefleet.vehicle.drone1");
  EXPECT_EQ(chosen[3].partition, "");
}

TEST(ReplaySelection, PatternsMatchTheDdsTopicOrTheChannelName) {
  const auto channels = recording_channels();

  EXPECT_EQ(ids(replay_channels(channels, {"onboard/*"})), (std::vector<std::uint16_t>{2, 3}));
  EXPECT_EQ(ids(replay_channels(channels, {"/drone1/*"})), (std::vector<std::uint16_t>{1, 2}));
  EXPECT_EQ(ids(replay_channels(channels, {"cinefleet/plan", "/drone2/onboard/vehicle_state"})),
            (std::vector<std::uint16_t>{3, 4}));
  EXPECT_TRUE(replay_channels(channels, {"/foxglove/*"}).empty());
  EXPECT_TRUE(replay_channels(channels, {"fleet_state"}).empty());  // a glob, not a substring
}

TEST(ReplaySelection, MessagesKeepTheirSpacingDividedByTheSpeed) {
  constexpr std::uint64_t first = 1'000'000'000'000ULL;

  EXPECT_EQ(replay_offset_ns(first, first, 4.0), 0U);
  EXPECT_EQ(replay_offset_ns(first + 2'000'000'000ULL, first, 4.0), 500'000'000U);
  EXPECT_EQ(replay_offset_ns(first + 3'000'000ULL, first, 1.0), 3'000'000U);
  EXPECT_EQ(replay_offset_ns(first + 1'000ULL, first, 0.5), 2'000U);
  EXPECT_EQ(replay_offset_ns(first - 5, first, 2.0), 0U);  // logged before the first (out of order): at once
}

}  // namespace
}  // namespace cf::recorder
