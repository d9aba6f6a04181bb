#include "cf/discovery_server/participant_roster.hpp"

#include <gtest/gtest.h>

namespace cf::discovery_server {
namespace {

TEST(ParticipantRoster, CountsEachParticipantOnceAndSaysWhoLeftAfterHowLong) {
  // Arrange
  ParticipantRoster roster;
  // Act
  const auto first = roster.joined("01.0f", "ual", 10.0);
  const auto again = roster.joined("01.0f", "ual", 11.0);  // a repeated announcement
  const auto second = roster.joined("02.0f", "mission-controller", 12.0);
  const auto gone = roster.left("01.0f", "lease expired", 25.5);
  const auto unknown = roster.left("09.0f", "removed", 26.0);
  // Assert
  EXPECT_EQ(first, "ual joined (01.0f), 1 served");
  EXPECT_TRUE(again.empty());
  EXPECT_EQ(second, "mission-controller joined (02.0f), 2 served");
  EXPECT_EQ(gone, "ual left (lease expired) after 15.5 s, 1 served");
  EXPECT_TRUE(unknown.empty());
  EXPECT_EQ(roster.size(), 1u);
  EXPECT_EQ(roster.summary(), "1 participants: mission-controller");
}

}  // namespace
}  // namespace cf::discovery_server
