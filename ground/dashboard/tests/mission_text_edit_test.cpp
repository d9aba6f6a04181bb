// The director's edits made in the mission's text: the numbers change, comments and layout stay.
#include "cf/dashboard/mission_text_edit.hpp"

#include <gtest/gtest.h>

namespace cf::dashboard {
namespace {

const std::string kMission = R"(# a comment that stays
shots:
  - id: overview   # the wide one
    type: static
    start: {event: START_RACE, delay: 0}
    duration: 20
    rt: {mode: virtual-traj, path: [{x: 30, y: 0}], heading: 0}
  - id: side-run
    start:
      event: START_RACE
    duration: 20.5 # s
    rt:
      path:
        - {x: 0, y: 0}
        - {x: 60, y: -2.5}
  - id: finish
    start: {after: overview}
    duration: 15
)";

TEST(MissionTextEdit, ChangesOnlyTheNumbersEdited) {
  // Arrange
  const std::vector<MissionTextEdit> edits{{"overview", 25.0, 3.5, {}, 0, 0},
                                           {"side-run", {}, {}, std::size_t{1}, 62.25, -4}};
  // Act
  const auto out = edit_mission_text(kMission, edits);
  // Assert
  ASSERT_TRUE(out) << out.error().message;
  std::string expected = kMission;
  expected.replace(expected.find("delay: 0}"), 9, "delay: 3.5}");
  expected.replace(expected.find("duration: 20\n"), 13, "duration: 25\n");
  expected.replace(expected.find("{x: 60, y: -2.5}"), 16, "{x: 62.25, y: -4}");
  EXPECT_EQ(*out, expected);
}

TEST(MissionTextEdit, ADelayIsAddedToAStartThatHasNoneInFlowOrBlockStyle) {
  // Arrange
  const std::string flow = "shots:\n  - id: a\n    start: {event: GO}\n    duration: 5\n";
  // Act
  const auto in_flow = edit_mission_text(flow, {{"a", {}, 2.0, {}, 0, 0}});
  const auto in_block = edit_mission_text(kMission, {{"side-run", 12.0, 1.25, {}, 0, 0}});
  // Assert
  ASSERT_TRUE(in_flow) << in_flow.error().message;
  EXPECT_EQ(*in_flow, "shots:\n  - id: a\n    start: {event: GO, delay: 2}\n    duration: 5\n");
  ASSERT_TRUE(in_block) << in_block.error().message;
  EXPECT_NE(in_block->find("    start:\n      event: START_RACE\n      delay: 1.25\n    duration: 12 # s\n"),
            std::string::npos)
      << *in_block;
}

TEST(MissionTextEdit, AnEditThatCannotBeMadeSaysWhichShotAndField) {
  // Arrange, Act
  const auto no_shot = edit_mission_text(kMission, {{"nope", 3.0, {}, {}, 0, 0}});
  const auto after = edit_mission_text(kMission, {{"finish", {}, 2.0, {}, 0, 0}});
  const auto no_point = edit_mission_text(kMission, {{"overview", {}, {}, std::size_t{4}, 1, 1}});
  const auto negative = edit_mission_text(kMission, {{"overview", -1.0, {}, {}, 0, 0}});
  const auto not_yaml = edit_mission_text("shots: [", {{"a", 1.0, {}, {}, 0, 0}});
  // Assert
  EXPECT_EQ(no_shot.error().message, "shots: no shot 'nope'");
  EXPECT_EQ(after.error().message,
            "shots.finish.start.delay: the shot does not start on an event (its start has no 'event')");
  EXPECT_EQ(no_point.error().message, "shots.overview.rt.path: no point 4");
  EXPECT_EQ(negative.error().message, "shots.overview.duration: must be above 0, not -1");
  EXPECT_EQ(not_yaml.error().message.rfind("the file is not YAML", 0), 0U) << not_yaml.error().message;
}

TEST(MissionTextEdit, NumbersAreWrittenAsAPersonWould) {
  EXPECT_EQ(yaml_number(20.0), "20");
  EXPECT_EQ(yaml_number(12.5), "12.5");
  EXPECT_EQ(yaml_number(-3.25), "-3.25");
  EXPECT_EQ(yaml_number(1.0 / 3.0), "0.333");
  EXPECT_EQ(yaml_number(-0.0001), "0");
}

}  // namespace
}  // namespace cf::dashboard
