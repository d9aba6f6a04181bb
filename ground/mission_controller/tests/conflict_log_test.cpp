#include "cf/mission_controller/conflict_log.hpp"

#include <gtest/gtest.h>

namespace cf::mission_controller {
namespace {

TEST(ConflictLog, BothDronesWarningsMakeOneRecordPerEpisode) {
  // Arrange
  ConflictLog log(1.0);
  // Act: alpha and bravo warn of each other from t = 10 to 12 (closest 6 m at 11.5), then again at 20.
  for (double t = 10.0; t <= 12.0 + 1e-9; t += 0.05) {
    log.on_warning("alpha", "bravo", true, true, 10.0 - std::min(t - 10.0, 1.5) * 2.0 / 0.5, t);
    log.on_warning("bravo", "alpha", true, true, 9.0, t + 0.01);
  }
  log.on_warning("bravo", "alpha", false, true, 12.0, 12.1);  // "over" closes nothing by itself
  log.on_warning("alpha", "bravo", true, false, 20.0, 20.0);
  // Assert
  ASSERT_EQ(log.records().size(), 2u);
  const auto& first = log.records()[0];
  EXPECT_EQ(first.first, "alpha");
  EXPECT_EQ(first.second, "bravo");
  EXPECT_DOUBLE_EQ(first.start, 10.0);
  EXPECT_NEAR(first.end, 12.01, 1e-9);
  EXPECT_NEAR(first.min_distance, 4.0, 1e-9);
  EXPECT_TRUE(first.enforced);
  EXPECT_EQ(first.warnings, 82u);
  EXPECT_FALSE(log.records()[1].enforced);
  EXPECT_EQ(log.to_json()[1]["drones"][1], "bravo");
  // Each drone's own span of warnings: both avoided the other.
  EXPECT_EQ(first.avoiding.at("alpha"), std::make_pair(10.0, first.avoiding.at("alpha").second));
  EXPECT_NEAR(first.avoiding.at("alpha").second, 12.0, 1e-9);
  EXPECT_NEAR(first.avoiding.at("bravo").first, 10.01, 1e-9);
  EXPECT_EQ(log.to_json()[0]["avoiding"]["bravo"].size(), 2u);
}

TEST(ConflictLog, ADroneThatHadTheWayHasNoSpanOfItsOwn) {
  // Arrange
  ConflictLog log(1.0);
  // Act: only the drone in transit warns (it gives way to the shooting one).
  for (double t = 30.0; t <= 31.0 + 1e-9; t += 0.05) log.on_warning("transit", "shooter", true, true, 8.0, t);
  // Assert
  ASSERT_EQ(log.records().size(), 1u);
  EXPECT_EQ(log.records()[0].avoiding.count("shooter"), 0u);
  EXPECT_NEAR(log.records()[0].avoiding.at("transit").second, 31.0, 1e-9);
}

TEST(ConflictLog, DifferentPairsAreSeparateRecords) {
  ConflictLog log(1.0);
  log.on_warning("d1", "d2", true, true, 8.0, 5.0);
  log.on_warning("d3", "d1", true, true, 7.0, 5.0);
  log.on_warning("d2", "d1", true, true, 6.0, 5.5);
  ASSERT_EQ(log.records().size(), 2u);
  EXPECT_EQ(log.records()[0].warnings, 2u);
  EXPECT_EQ(log.records()[1].first, "d1");
  EXPECT_EQ(log.records()[1].second, "d3");
}

}  // namespace
}  // namespace cf::mission_controller
