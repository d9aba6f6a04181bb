// The recording's channels, schemas and derived Foxglove messages, and what `cinefleet info` reads back.
#include "cf/recorder/recording.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cf/common/mcap/mcap_reader.hpp"
#include "cf/recorder/recording_info.hpp"

namespace cf::recorder {
namespace {

using nlohmann::json;

struct TempRecording {
  std::string path =
      (std::filesystem::temp_directory_path() / ("cf-recording-" + std::to_string(::getpid()) + ".mcap")).string();
  ~TempRecording() { std::filesystem::remove(path); }
};

constexpr std::uint64_t kSecond = 1'000'000'000ULL;

std::unique_ptr<mcap::Writer> writer(const std::string& path) {
  auto w = mcap::Writer::create(path);
  EXPECT_TRUE(w) << w.error().message;
  return std::move(*w);
}

RecordedSample sample(std::string_view topic, std::string_view partition, std::uint64_t t,
                      const std::vector<std::uint8_t>& cdr) {
  return {topic, "cinefleet::msg::DroneState", partition, cdr, t, t - 1000, 0};
}

TEST(Recording, ChannelTopicsNameTheDroneOfAVehiclePartition) {
  EXPECT_EQ(channel_topic("cinefleet/plan", ""), "/cinefleet/plan");
  EXPECT_EQ(channel_topic("onboard/vehicle_state", "cinefleet.vehicle.drone2"), "/drone2/onboard/vehicle_state");
  EXPECT_EQ(channel_topic("cinefleet/x", "other"), "/other/cinefleet/x");
}

TEST(Recording, EachTopicAndPartitionIsAChannelWithItsIdlAndTheBytesAsTheyCame) {
  // Arrange
  TempRecording f;
  const std::vector<std::uint8_t> a{0, 1, 0, 0, 7, 7}, b{0, 1, 0, 0, 9};
  {
    Recording r(writer(f.path), "module cinefleet { module msg { struct DroneState {}; }; };");
    // Act
    ASSERT_TRUE(r.record(sample("cinefleet/fleet_state", "cinefleet.vehicle.drone1", 10 * kSecond, a)));
    ASSERT_TRUE(r.record(sample("cinefleet/fleet_state", "cinefleet.vehicle.drone2", 10 * kSecond + 5, b)));
    ASSERT_TRUE(r.record(sample("cinefleet/fleet_state", "cinefleet.vehicle.drone1", 11 * kSecond, b)));
    EXPECT_EQ(r.counts().at("/drone1/cinefleet/fleet_state"), 2u);
    ASSERT_TRUE(r.close());
  }
  // Assert
  auto reader = mcap::Reader::open(f.path);
  ASSERT_TRUE(reader);
  const auto summary = reader->summary();
  ASSERT_TRUE(summary) << summary.error().message;
  ASSERT_EQ(summary->channels.size(), 2u);
  EXPECT_EQ(summary->channels[0].topic, "/drone1/cinefleet/fleet_state");
  EXPECT_EQ(summary->channels[0].message_encoding, "cdr");
  EXPECT_EQ(summary->channels[0].metadata.at("dds_topic"), "cinefleet/fleet_state");
  EXPECT_EQ(summary->channels[0].metadata.at("dds_partition"), "cinefleet.vehicle.drone1");
  ASSERT_EQ(summary->schemas.size(), 1u);  // one type, one schema for both channels
  EXPECT_EQ(summary->schemas[0].name, "cinefleet::msg::DroneState");
  EXPECT_EQ(summary->schemas[0].encoding, "omgidl");
  std::vector<std::vector<std::uint8_t>> bytes;
  reader->scan([&](const mcap::Schema*, const mcap::Channel&, const mcap::MessageView& m) {
    bytes.emplace_back(m.data.begin(), m.data.end());
    EXPECT_EQ(m.publish_time, m.log_time - 1000);
  });
  EXPECT_EQ(bytes, (std::vector<std::vector<std::uint8_t>>{a, b, b}));
}

TEST(Recording, PositionsBecomeLocationFixesAndATenHertzScene) {
  // Arrange: a drone at 20 Hz for 1 s, a target estimate at 37.41 N 6.0 W, sigma 1.5 m.
  TempRecording f;
  {
    Recording r(writer(f.path), "");
    Position target{"rider", true, 37.41, -6.0, 12.0, Vec3(5, 6, 2), 0.0, 1.5, 10 * kSecond};
    ASSERT_TRUE(r.record_position(target));
    for (int k = 0; k < 20; ++k) {
      const std::uint64_t t = 10 * kSecond + static_cast<std::uint64_t>(k) * kSecond / 20;
      ASSERT_TRUE(r.record_position({"drone1", false, 37.4106, -6.0016, 20.0, Vec3(k, 0, 10), M_PI / 2, 0.0, t}));
    }
    ASSERT_TRUE(r.close());
  }
  // Act
  auto reader = mcap::Reader::open(f.path);
  ASSERT_TRUE(reader);
  std::vector<json> fixes, scenes;
  std::vector<std::string> schemas;
  reader->scan([&](const mcap::Schema* s, const mcap::Channel& c, const mcap::MessageView& m) {
    const json j = json::parse(std::string(m.data.begin(), m.data.end()));
    ASSERT_EQ(c.message_encoding, "json");
    ASSERT_NE(s, nullptr);
    EXPECT_EQ(s->encoding, "jsonschema");
    (c.topic == "/foxglove/scene" ? scenes : fixes).push_back(j);
    if (c.topic == "/foxglove/scene") {
      EXPECT_EQ(s->name, "foxglove.SceneUpdate");
    }
  });
  // Assert: a fix per position, the target's with its covariance; the scene every 100 ms (10 in 1 s),
  // the drone's arrow along its yaw (90 degrees: north), both entities drawn.
  ASSERT_EQ(fixes.size(), 21u);
  EXPECT_DOUBLE_EQ(fixes[0]["latitude"].get<double>(), 37.41);
  EXPECT_DOUBLE_EQ(fixes[0]["position_covariance"][0].get<double>(), 2.25);
  EXPECT_EQ(fixes[0]["position_covariance_type"], 2);
  EXPECT_EQ(fixes[1]["frame_id"], "drone1");
  ASSERT_EQ(scenes.size(), 10u);
  const auto& last = scenes.back()["entities"];
  ASSERT_EQ(last.size(), 2u);
  const json& drone = last[0]["id"] == "drone1" ? last[0] : last[1];
  EXPECT_NEAR(drone["arrows"][0]["pose"]["orientation"]["z"].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(drone["frame_id"], "enu");
  EXPECT_DOUBLE_EQ(drone["spheres"][0]["pose"]["position"]["x"].get<double>(), 18.0);
}

TEST(Recording, InfoGivesCountsRatesAndTheLongestGap) {
  // Arrange: 10 Hz for 2 s, a 1.5 s hole, 10 Hz for 1 s more (31 samples).
  TempRecording f;
  {
    Recording r(writer(f.path), "");
    const std::vector<std::uint8_t> cdr{0, 1, 0, 0};
    std::uint64_t t = 100 * kSecond;
    for (int k = 0; k <= 20; ++k, t += kSecond / 10) ASSERT_TRUE(r.record(sample("cinefleet/event", "", t, cdr)));
    t += kSecond * 3 / 2 - kSecond / 10;
    for (int k = 0; k < 10; ++k, t += kSecond / 10) ASSERT_TRUE(r.record(sample("cinefleet/event", "", t, cdr)));
    ASSERT_TRUE(r.close());
  }
  // Act
  const auto info = read_info(f.path);
  // Assert
  ASSERT_TRUE(info) << info.error().message;
  EXPECT_TRUE(info->indexed);
  EXPECT_EQ(info->messages, 31u);
  ASSERT_EQ(info->channels.size(), 1u);
  const auto& c = info->channels[0];
  EXPECT_EQ(c.topic, "/cinefleet/event");
  EXPECT_NEAR(c.longest_gap, 1.5, 1e-6);
  EXPECT_NEAR(c.gap_at, 2.0, 1e-6);
  EXPECT_NEAR(c.rate, 30.0 / 4.4, 1e-6);  // 30 intervals over 2 + 1.5 + 0.9 s
  EXPECT_NE(format_info(*info).find("/cinefleet/event"), std::string::npos);
}

TEST(Recording, InfoCountsTheSamplesLostBetweenAWriterAndTheRecording) {
  // Arrange: one writer's samples 1-10 but 4, 7 and 8 (3 lost); a channel two writers interleave
  // (1, 1, 2, 2): not counted.
  TempRecording f;
  {
    Recording r(writer(f.path), "");
    const std::vector<std::uint8_t> cdr{0, 1, 0, 0};
    std::uint64_t t = 100 * kSecond;
    for (std::uint32_t n : {1, 2, 3, 5, 6, 9, 10}) {
      RecordedSample s = sample("cinefleet/plan", "", t += kSecond / 10, cdr);
      s.sequence = n;
      ASSERT_TRUE(r.record(s));
    }
    for (std::uint32_t n : {1, 1, 2, 2}) {
      RecordedSample s = sample("cinefleet/event", "", t += kSecond / 10, cdr);
      s.sequence = n;
      ASSERT_TRUE(r.record(s));
    }
    ASSERT_TRUE(r.close());
  }
  // Act
  const auto info = read_info(f.path);
  ASSERT_TRUE(info) << info.error().message;
  const Losses l = losses(*info);
  // Assert
  EXPECT_EQ(l.samples, 3u);
  EXPECT_EQ(l.channels, 1u);
  EXPECT_EQ(l.accounted, 1u);
  EXPECT_EQ(l.unaccounted, 1u);
  EXPECT_NE(format_info(*info).find("dropped: 3 samples on the way, on 1 of the 1 channels of one writer (1 channels "
                                    "of several writers not counted)"),
            std::string::npos)
      << format_info(*info);
}

}  // namespace
}  // namespace cf::recorder
