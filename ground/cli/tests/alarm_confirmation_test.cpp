#include "alarm_confirmation.hpp"

#include <gtest/gtest.h>

namespace cf::cli {
namespace {

const std::string kOurs = "alarm from the ground: abort: flying to landing site 1 (60, -55)";

TEST(AlarmConfirmation, ANamedDroneIsConfirmedByItsFirstEmergencyStatusWithTheTimeFromTheRequest) {
  // Arrange
  AlarmConfirmation c("drone1", "abort");
  // Act: drone2 in emergency (not ours), drone1 running, then drone1 in emergency at 0.21 s.
  c.on_scheduler("drone2", true, kOurs, 0.10);
  c.on_scheduler("drone1", false, "", 0.12);
  const bool before = c.done(0.15);
  c.on_scheduler("drone1", true, kOurs, 0.21);
  c.on_scheduler("drone1", true, kOurs, 1.30);  // the 1 Hz status again: not a second confirmation
  // Assert
  EXPECT_FALSE(before);
  EXPECT_TRUE(c.done(0.21));
  ASSERT_EQ(c.confirmed().size(), 1u);
  EXPECT_EQ(c.confirmed()[0].drone, "drone1");
  EXPECT_DOUBLE_EQ(c.confirmed()[0].after, 0.21);
  EXPECT_TRUE(c.confirmed()[0].by_this_alarm);
  EXPECT_EQ(AlarmConfirmation::describe(c.confirmed()[0]), "drone1 in emergency 0.21 s after the request");
}

TEST(AlarmConfirmation, ADroneAlreadyInEmergencyForAnotherReasonIsSaidSo) {
  AlarmConfirmation c("drone1", "abort");
  c.on_scheduler("drone1", true, "low battery (12 %): flying to landing site 1", 0.05);
  ASSERT_TRUE(c.done(0.05));
  EXPECT_FALSE(c.confirmed()[0].by_this_alarm);
  EXPECT_EQ(AlarmConfirmation::describe(c.confirmed()[0]),
            "drone1 already in emergency (0.05 s after the request): low battery (12 %): flying to landing site 1");
}

TEST(AlarmConfirmation, EveryDroneWaitsForTheMissionControllersListNotJustTheSchedulersHeardSoFar) {
  // Arrange
  AlarmConfirmation c("", "abort");
  // Act: drone1 confirms before drone2's scheduler is heard; the controller lists both.
  c.on_scheduler("drone1", true, kOurs, 0.20);
  const bool with_one_heard = c.done(0.25);
  c.on_mission_drones({"drone1", "drone2"});
  const bool listed_one_confirmed = c.done(0.30);
  const auto waiting = c.waiting();
  c.on_scheduler("drone2", true, kOurs, 0.40);
  // Assert
  EXPECT_FALSE(with_one_heard);
  EXPECT_FALSE(listed_one_confirmed);
  EXPECT_EQ(waiting, std::vector<std::string>{"drone2"});
  EXPECT_TRUE(c.done(0.40));
  EXPECT_EQ(c.confirmed().size(), 2u);
}

TEST(AlarmConfirmation, EveryDroneWithoutAMissionControllerIsTheSchedulersHeardWithinTheSettlingTime) {
  AlarmConfirmation c("", "abort", /*settle=*/2.0);
  c.on_scheduler("drone1", true, kOurs, 0.20);
  EXPECT_FALSE(c.done(1.9));
  EXPECT_TRUE(c.done(2.0));
  c.on_scheduler("drone3", false, "", 2.1);  // heard late: waited for too
  EXPECT_FALSE(c.done(2.1));
  EXPECT_EQ(c.waiting(), std::vector<std::string>{"drone3"});
}

TEST(AlarmConfirmation, ANamedDroneNeverHeardIsWaitedForAndNotHeard) {
  AlarmConfirmation c("drone7", "abort");
  c.on_scheduler("drone1", false, "", 0.1);
  c.on_mission_drones({"drone1", "drone2"});
  EXPECT_FALSE(c.done(5.0));
  EXPECT_FALSE(c.heard("drone7"));
  EXPECT_TRUE(c.heard("drone1"));
  EXPECT_EQ(c.waiting(), std::vector<std::string>{"drone7"});
}

}  // namespace
}  // namespace cf::cli
