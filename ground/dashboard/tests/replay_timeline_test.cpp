// A recording cut into the page's deltas and keyframes: seeking to t from the last keyframe before it
// and the deltas after gives the view as it was at t.
#include "cf/dashboard/replay_timeline.hpp"

#include <gtest/gtest.h>

#include "view_samples.hpp"

namespace cf::dashboard {
namespace {

TEST(ReplayTimeline, DeltasEveryPeriodAndKeyframesEveryTenSecondsGiveTheViewAtAnyTime) {
  // Arrange: the drone at x = t, a sample every 0.1 s from t=0 to 25; deltas every 0.5 s, keyframes 10 s.
  const Mission m = test::demo_drones(1);
  ReplayTimeline timeline(m, 0.5, 10.0);
  // Act
  for (int i = 0; i <= 250; ++i) {
    const double t = 0.1 * i;
    timeline.at(t);
    timeline.view().on_drone_state(test::flying_at("drone1", t, t));
  }
  const auto doc = timeline.document();
  // Assert: keyframes at 0, 10, 20; the one at 10 has the drone of the period before it, x = 9.9 or so.
  ASSERT_EQ(doc["keyframes"].size(), 3U);
  EXPECT_DOUBLE_EQ(doc["keyframes"][1]["t"].get<double>(), 10.0);
  const double x_at_10 = doc["keyframes"][1]["sections"]["drones"]["drone1"]["position"][0].get<double>();
  EXPECT_NEAR(x_at_10, 9.9, 0.101);
  EXPECT_NEAR(doc["start"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(doc["end"].get<double>(), 25.5, 1e-9);
  // A delta per period that changed (50 periods, the first keyframe's at t=0 before any state) ...
  EXPECT_GE(doc["deltas"].size(), 50U);
  double last = -1.0;
  for (const auto& d : doc["deltas"]) {
    EXPECT_GT(d["t"].get<double>(), last);
    last = d["t"].get<double>();
    const double x = d["sections"]["drones"]["drone1"]["position"][0].get<double>();
    EXPECT_LE(x, d["t"].get<double>() + 1e-9);  // never a sample from after its cut
    EXPECT_GT(x, d["t"].get<double>() - 0.5 - 1e-9);
  }
  EXPECT_EQ(doc["map"]["drones"].size(), 1U) << doc["map"].dump();
}

}  // namespace
}  // namespace cf::dashboard
