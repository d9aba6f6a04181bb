// The director's holds of a gimbal, as the log keeps them: one record per hold, ended by the hand-back
// or by the samples stopping.
#include "cf/mission_controller/hand_log.hpp"

#include <gtest/gtest.h>

namespace cf::mission_controller {
namespace {

TEST(HandLog, AHoldRunsFromTheFirstSampleToTheHandBack) {
  // Arrange
  HandLog log(1.0);
  // Act: taken at 10.0, resent every 0.2 s, handed back at 12.1.
  for (double t = 10.0; t < 12.05; t += 0.2) log.on_sample("drone1", true, "dashboard 10.0.0.7", t);
  log.on_sample("drone1", false, "dashboard 10.0.0.7", 12.1);
  // Assert
  ASSERT_EQ(log.records().size(), 1u);
  const HandRecord& r = log.records()[0];
  EXPECT_EQ(r.drone, "drone1");
  EXPECT_EQ(r.who, "dashboard 10.0.0.7");
  EXPECT_DOUBLE_EQ(r.start, 10.0);
  EXPECT_DOUBLE_EQ(r.end, 12.1);
  EXPECT_TRUE(r.handed_back);
}

TEST(HandLog, SilenceLongerThanTheQuietTimeEndsAHoldAtItsLastSample) {
  // Arrange
  HandLog log(1.0);
  // Act: samples at 5.0 and 5.2, then nothing until 8.0 (a page closed, then opened again).
  log.on_sample("drone2", true, "a", 5.0);
  log.on_sample("drone2", true, "a", 5.2);
  log.on_sample("drone2", true, "b", 8.0);
  // Assert: two holds; the first ended at 5.2, not handed back; the second is b's.
  ASSERT_EQ(log.records().size(), 2u);
  EXPECT_DOUBLE_EQ(log.records()[0].end, 5.2);
  EXPECT_FALSE(log.records()[0].handed_back);
  EXPECT_EQ(log.records()[1].who, "b");
  EXPECT_DOUBLE_EQ(log.records()[1].start, 8.0);
  const auto j = log.to_json();
  EXPECT_EQ(j[1]["drone"], "drone2");
}

TEST(HandLog, HoldsOfTwoDronesAreApartAndAReleaseWithoutAHoldIsNothing) {
  // Arrange
  HandLog log(1.0);
  // Act
  log.on_sample("drone1", false, "a", 1.0);
  log.on_sample("drone1", true, "a", 2.0);
  log.on_sample("drone2", true, "a", 2.1);
  log.on_sample("drone1", false, "a", 3.0);
  // Assert
  ASSERT_EQ(log.records().size(), 2u);
  EXPECT_TRUE(log.records()[0].handed_back);
  EXPECT_DOUBLE_EQ(log.records()[0].end, 3.0);
  EXPECT_FALSE(log.records()[1].handed_back);
  EXPECT_DOUBLE_EQ(log.records()[1].end, 2.1);
}

}  // namespace
}  // namespace cf::mission_controller
