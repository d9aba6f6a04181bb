#include "cf/event_detector/event_detector.hpp"

#include <gtest/gtest.h>

namespace cf::event_detector {
namespace {

Mission finish_line_mission() {
  Mission m;
  EventSpec start;
  start.id = "START";
  m.events.push_back(start);  // manual: never detected
  EventSpec finish;
  finish.id = "FINISH_LINE";
  finish.automatic = true;
  finish.when_target = "boat";
  finish.when_point = Vec3(50, 0, 0);
  finish.when_radius = 5.0;
  m.events.push_back(finish);
  return m;
}

TargetFix boat_at(double t, const std::string& estimator = "d1") {
  return {"boat", estimator, Vec3(2.0 * t, 0.0, 0.0), t, false};  // east at 2 m/s from x = 0
}

TEST(EventDetector, FiresOnceAtTheInterpolatedCrossingTime) {
  // Enters the 5 m circle around x = 50 at x = 45, i.e. t = 22.5 s; estimates every 0.07 s miss it.
  EventDetector detector(finish_line_mission(), DetectorSettings{});
  std::vector<DetectedEvent> fired;
  for (int i = 0; i < 500; ++i) {
    for (const auto& e : detector.on_estimate(boat_at(i * 0.07))) fired.push_back(e);
  }
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_EQ(fired[0].event_id, "FINISH_LINE");
  EXPECT_NEAR(fired[0].time, 22.5, 1e-9);
  EXPECT_NE(fired[0].reason.find("boat"), std::string::npos);
  EXPECT_EQ(detector.watching(), 0u);
}

TEST(EventDetector, AnotherDronesEstimateDoesNotFireItAgain) {
  EventDetector detector(finish_line_mission(), DetectorSettings{});
  detector.on_estimate(boat_at(20.0, "d1"));
  ASSERT_EQ(detector.on_estimate(boat_at(23.0, "d1")).size(), 1u);
  detector.on_estimate(boat_at(20.0, "d2"));
  EXPECT_TRUE(detector.on_estimate(boat_at(23.0, "d2")).empty());
}

TEST(EventDetector, StaleOldAndForeignEstimatesAreNotEvidence) {
  EventDetector detector(finish_line_mission(), DetectorSettings{});
  TargetFix stale = boat_at(24.0);
  stale.stale = true;
  EXPECT_TRUE(detector.on_estimate(stale).empty());
  TargetFix other = boat_at(24.0);
  other.target_id = "kayak";
  EXPECT_TRUE(detector.on_estimate(other).empty());
  detector.on_estimate(boat_at(10.0));
  EXPECT_TRUE(detector.on_estimate(boat_at(9.0)).empty());  // older than the last: ignored
  EXPECT_EQ(detector.watching(), 1u);
}

TEST(EventDetector, AGapTooLongForInterpolationGivesTheFirstInsideTime) {
  EventDetector detector(finish_line_mission(), DetectorSettings{1.0});
  detector.on_estimate(boat_at(20.0));
  const auto fired = detector.on_estimate(boat_at(23.0));  // 3 s after the last one outside
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_DOUBLE_EQ(fired[0].time, 23.0);
}

TEST(EventDetector, AnEventAlreadyRaisedNeverFires) {
  EventDetector detector(finish_line_mission(), DetectorSettings{});
  detector.on_raised("FINISH_LINE");  // by the director, or by this detector before a restart
  detector.on_estimate(boat_at(20.0));
  EXPECT_TRUE(detector.on_estimate(boat_at(23.0)).empty());
  detector.on_raised("START");  // not ours: changes nothing
  EXPECT_EQ(detector.watching(), 0u);
}

TEST(EventDetector, HeightDoesNotMatterOnlyThePlaceOnTheCourse) {
  EventDetector detector(finish_line_mission(), DetectorSettings{});
  TargetFix high = boat_at(24.0);
  high.position.z() = 30.0;
  EXPECT_EQ(detector.on_estimate(high).size(), 1u);
}

}  // namespace
}  // namespace cf::event_detector
