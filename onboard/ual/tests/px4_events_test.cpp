#include "cf/ual/mavlink/px4_events.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace cf::ual {
namespace {

// Two components as PX4's metadata has them: component 1's arming checks with an enum and a bitfield.
constexpr const char* kMetadata = R"({"version": 2, "components": {
  "0": {"namespace": "common", "enums": {}, "event_groups": {"default": {"events": {
    "7": {"name": "plain", "message": "Calibration started"}}}}},
  "1": {"namespace": "px4",
    "enums": {
      "navigation_mode_group_t": {"type": "uint32_t", "is_bitfield": true, "entries": {
        "1": {"name": "manual", "description": "Manual"}, "4": {"name": "pos", "description": "Position"}}},
      "failsafe_action_t": {"type": "uint8_t", "entries": {
        "0": {"name": "none", "description": ""}, "3": {"name": "land", "description": "Land"}}}},
    "event_groups": {"arming_check": {"events": {
      "10011251": {"name": "check_no_gpos", "message": "Navigation error: No valid global position estimate",
                   "arguments": [{"name": "modes", "type": "navigation_mode_group_t"},
                                 {"name": "health_component_index", "type": "uint8_t"}]},
      "42": {"name": "battery", "message": "Battery {3} missing, {4:.1m_v} up, {5} then {6}",
             "arguments": [{"name": "modes", "type": "px4::navigation_mode_group_t"},
                           {"name": "index", "type": "uint8_t"}, {"name": "arg0", "type": "int16_t"},
                           {"name": "alt", "type": "float"}, {"name": "what", "type": "px4::failsafe_action_t"},
                           {"name": "modes2", "type": "navigation_mode_group_t"}]}}}}}}})";

std::uint32_t id_of(std::uint32_t component, std::uint32_t sub) {
  return (component << 24) | sub;
}

TEST(Px4Events, AnEventWithoutArgumentsIsItsMessage) {
  // Arrange
  const auto events = Px4Events::parse(kMetadata, "test");
  ASSERT_TRUE(events) << events.error().message;
  // Act
  const auto words = events->describe(id_of(1, 10011251), std::array<std::uint8_t, 40>{});
  // Assert
  ASSERT_TRUE(words);
  EXPECT_EQ(words->text, "Navigation error: No valid global position estimate");
  EXPECT_EQ(words->group, "arming_check");
  EXPECT_EQ(words->modes, 0U);  // its first argument, the modes (all zero here)
  EXPECT_EQ(events->mode_group("pos"), 4U);
  EXPECT_FALSE(events->mode_group("takeoff"));
  EXPECT_EQ(events->describe(id_of(0, 7), {})->text, "Calibration started");
  EXPECT_EQ(events->size(), 3U);
}

TEST(Px4Events, ArgumentsArePackedLittleEndianEachByItsTypeAndEnumsAreTheirWords) {
  // Arrange: modes 0b101 (4 bytes), index 2, arg0 -3 (int16 0xfffd), alt 12.25 (float), what 3 (Land),
  // modes2 4 (Position).
  const auto events = Px4Events::parse(kMetadata, "test");
  ASSERT_TRUE(events);
  std::array<std::uint8_t, 40> args{};
  args[0] = 5;
  args[4] = 2;
  args[5] = 0xfd;
  args[6] = 0xff;
  const float alt = 12.25F;
  std::memcpy(&args[7], &alt, sizeof alt);
  args[11] = 3;
  args[12] = 4;
  // Act
  const auto words = events->describe(id_of(1, 42), args);
  // Assert
  ASSERT_TRUE(words);
  EXPECT_EQ(words->text, "Battery -3 missing, 12.2 m up, Land then Position");
  EXPECT_EQ(words->modes, 5U);
}

TEST(Px4Events, AnUnknownIdIsNoWordsAndArgumentsCutShortAreMarked) {
  // Arrange
  const auto events = Px4Events::parse(kMetadata, "test");
  ASSERT_TRUE(events);
  const std::array<std::uint8_t, 6> short_args{5, 0, 0, 0, 2, 0xfd};  // arg0's second byte missing
  // Act / Assert
  EXPECT_FALSE(events->describe(id_of(1, 43), {}));
  EXPECT_EQ(events->describe(id_of(1, 42), short_args)->text, "Battery ? missing, ? m up, ? then ?");
}

TEST(Px4Events, BadMetadataIsAnErrorNamingTheFile) {
  // Arrange
  const auto dir = std::filesystem::temp_directory_path() / "cf-px4-events-test";
  std::filesystem::create_directories(dir);
  const auto packed = (dir / "broken.json.xz").string();
  std::ofstream(packed) << "not xz at all";
  // Act
  const auto not_json = Px4Events::parse("{\"version\": 2}", "events.json");
  const auto bad_id =
      Px4Events::parse(R"({"components": {"1": {"event_groups": {"g": {"events": {"x1": {}}}}}}})", "e.json");
  const auto not_xz = Px4Events::load(packed);
  const auto missing = Px4Events::load((dir / "none.json").string());
  // Assert
  ASSERT_FALSE(not_json);
  EXPECT_EQ(not_json.error().message, "events.json: not PX4 events metadata (no \"components\" object)");
  ASSERT_FALSE(bad_id);
  EXPECT_EQ(bad_id.error().message, "e.json: event id \"x1\" is not a 24-bit number");
  ASSERT_FALSE(not_xz);
  EXPECT_NE(not_xz.error().message.find(packed + ": not a whole xz file"), std::string::npos) << not_xz.error().message;
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().message, (dir / "none.json").string() + ": cannot be read");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace cf::ual
