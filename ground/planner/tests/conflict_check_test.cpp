#include "cf/planner/conflict_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <regex>

#include "cf/planner/planner.hpp"
#include "mission_text.hpp"
#include "random_missions.hpp"

namespace cf::planner {
namespace {

// Two fly-through shots on one line in opposite directions at 4 m/s, from x = -30 and x = 30 at t = 40:
// their references meet at x = 0 at t = 47.5; 5 m apart from 46.875 to 48.125 s. At 55 each flies home
// along the same line at 4 m/s (cruise 0.8 x 5), after running on 4^2 / (2 x 3.5) = 2.29 m while it
// brakes (the default timing's 3.5 m/s^2): 4.57 m more, 1.14 s at 4 m/s; they meet again at x = 0 at
// about 55 + 30 / 4 + 1.14 = 63.64 (both set off alike: their speeding up moves the meeting little).
std::string head_on(double y_offset) {
  const std::string shot =
      "type: fly-through, start: {event: GO}, duration: 15, st: {type: none}, "
      "params: {z_0: 10, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}";
  const std::string y = std::to_string(y_offset);
  return fixtures::mission_text("  - {id: west, home: {x: -34, y: 0}}\n  - {id: east, home: {x: 34, y: " + y + "}}\n",
                                "  - {id: GO, expected_at: 40}\n",
                                "  - {id: eastbound, drone: west, " + shot +
                                    ", rt: {mode: virtual-traj, path: [{x: -30, y: 0}, {x: 30, y: 0}], speed: 4}}\n"
                                    "  - {id: westbound, drone: east, " +
                                    shot + ", rt: {mode: virtual-traj, path: [{x: 30, y: " + y + "}, {x: -30, y: " + y +
                                    "}], speed: 4}}\n");
}

// Conflicts as planned: no courses, none resolved.
PlannerSettings distance_only() {
  PlannerSettings s;
  s.conflict_separation = 5.0;
  s.conflict_horizon = 0.0;
  s.resolve_conflicts = false;
  return s;
}

TEST(PlannedConflicts, TwoReferencesMeetingHeadOnAreOneConflictWhereAndWhenTheyMeet) {
  // Arrange
  const Mission m = fixtures::load(head_on(0.0));
  // Act
  const auto plan = plan_mission(m, distance_only());
  // Assert
  ASSERT_TRUE(plan) << plan.error().message;
  ASSERT_EQ(plan->conflicts.size(), 2u);
  const PlannedConflict& c = plan->conflicts[0];
  EXPECT_EQ(c.first, "west");
  EXPECT_EQ(c.second, "east");
  EXPECT_EQ(c.first_action, "eastbound");
  EXPECT_EQ(c.second_action, "westbound");
  EXPECT_NEAR(c.at, 47.5, 0.2);
  EXPECT_NEAR(c.min_distance, 0.0, 1.7);  // sampled every 0.2 s at 8 m/s closing
  EXPECT_NEAR(c.where.x(), 0.0, 1.0);
  EXPECT_NEAR(c.where.z(), 10.0, 0.5);
  EXPECT_NEAR(c.start, 46.875, 0.25);
  EXPECT_NEAR(c.end, 48.125, 0.25);
  EXPECT_EQ(plan->conflicts[1].first_action, "go-to-home");
  EXPECT_EQ(plan->conflicts[1].second_action, "go-to-home");
  EXPECT_NEAR(plan->conflicts[1].at, 63.64, 0.5);
  ASSERT_FALSE(plan->warnings.empty());
  const auto warning = std::find_if(plan->warnings.begin(), plan->warnings.end(), [](const std::string& w) {
    return w.find("planned conflict: west (eastbound) and east (westbound) come within") != std::string::npos;
  });
  EXPECT_NE(warning, plan->warnings.end());
}

TEST(PlannedConflicts, ParallelReferencesFurtherApartThanTheSeparationAreNone) {
  const auto plan = plan_mission(fixtures::load(head_on(6.0)), distance_only());
  ASSERT_TRUE(plan);
  EXPECT_TRUE(plan->conflicts.empty());
}

TEST(PlannedConflicts, CoursesThatMeetWithinTheHorizonAreAConflictFromWhenAvoidanceWouldAct) {
  // Arrange: the head-on references of the first test, closing at 8 m/s from 60 m apart at t = 40: their
  // courses come within 5 m inside 6 s once they are closer than 6 x 8 + 5 = 53 m, from t = 40.875 on
  // (the grid's 41.0). And the same pair 6 m apart (wider than the separation on the courses too): none.
  const Mission m = fixtures::load(head_on(0.0));
  PlannerSettings s;
  s.conflict_separation = 5.0;
  s.conflict_horizon = 6.0;
  s.conflict_course_separation = 5.0;
  s.resolve_conflicts = false;
  // Act
  const auto plan = plan_mission(m, s);
  const auto wide = plan_mission(fixtures::load(head_on(6.0)), s);
  // Assert
  ASSERT_TRUE(plan && wide);
  ASSERT_GE(plan->conflicts.size(), 1u);
  const PlannedConflict& c = plan->conflicts[0];
  EXPECT_EQ(c.first_action, "eastbound");
  EXPECT_NEAR(c.start, 40.875, 0.2);
  EXPECT_NEAR(c.end, 48.125, 0.25);
  EXPECT_NEAR(c.at, 47.5, 0.2);
  EXPECT_NEAR(c.closest_course, 0.0, 1e-6);
  EXPECT_TRUE(wide->conflicts.empty());
}

TEST(ConflictResolution, TheWayHomeAlongTheSameLineIsFlownInALayerAboveTheOther) {
  // Arrange: after the head-on shots, west flies home from x = 30 and east from x = -30 along y = 0 at
  // 10 m, 4 m/s: they would meet at t~62.5. The shots' own conflict cannot be moved (both are shooting).
  const Mission m = fixtures::load(head_on(0.0));
  PlannerSettings s;
  s.conflict_separation = 5.0;
  s.resolve_conflicts = true;
  // Act
  const auto plan = plan_mission(m, s);
  // Assert: west's way home goes up 11 m at x = 30 (the course separation 10 + 1), across at 21 m and
  // down over its home: 5.5 s up at 2 m/s, 64 m at 4 m/s, 5.5 s down, two corners of 1 s and 4 / 3.5 s to
  // set off and stop at 3.5 m/s^2: 30.14 s.
  ASSERT_TRUE(plan) << plan.error().message;
  ASSERT_EQ(plan->resolved.size(), 1u);
  EXPECT_EQ(plan->resolved[0].drone, "west");
  EXPECT_EQ(plan->resolved[0].action, "go-to-home");
  EXPECT_DOUBLE_EQ(plan->resolved[0].layer, 21.0);
  ASSERT_EQ(plan->conflicts.size(), 1u);
  EXPECT_EQ(plan->conflicts[0].first_action, "eastbound");
  const auto& west = plan->plans[0].actions;
  const auto home = std::find_if(west.begin(), west.end(), [](const PlannedAction& a) { return a.id == "go-to-home"; });
  ASSERT_NE(home, west.end());
  ASSERT_EQ(home->navigation.waypoints.size(), 3u);
  EXPECT_TRUE(home->navigation.waypoints[0].isApprox(Vec3(30, 0, 21)));
  EXPECT_TRUE(home->navigation.waypoints[1].isApprox(Vec3(-34, 0, 21)));
  EXPECT_TRUE(home->navigation.waypoints[2].isApprox(Vec3(-34, 0, 10)));
  EXPECT_NEAR(home->planned_end - home->planned_start, 29.0 + 4.0 / 3.5, 1e-9);
  EXPECT_NEAR(west.back().planned_start, home->planned_end, 1e-9);  // the landing comes later
  EXPECT_NE(std::find_if(plan->warnings.begin(), plan->warnings.end(),
                         [](const std::string& w) {
                           return w.rfind("conflict resolved in the plan: west flies go-to-home at 21 m", 0) == 0;
                         }),
            plan->warnings.end());
}

TEST(PlannedTrajectory, OutOfAMovingShotTheGoToRunsOnAlongItsCourseWhileItBrakes) {
  // Arrange: the eastbound shot ends at x = 30 at t = 55 moving east at 4 m/s; its go-to goes home west.
  const Mission m = fixtures::load(head_on(0.0));
  const auto plan = plan_mission(m, distance_only());
  ASSERT_TRUE(plan) << plan.error().message;
  const DronePlan& west = plan->plans[0];
  // Act
  const PlannedTrajectory turning(west, m, m.drones[0].home, 0.0);
  const PlannedTrajectory braking(west, m, m.drones[0].home, 2.0);
  // Assert: at once, it is west of 30 just after 55; braking at 2 m/s^2 it runs on 4^2 / 4 = 4 m east
  // first (the go-to's planned time spread over the longer path).
  ASSERT_TRUE(turning.position(55.4) && braking.position(55.4));
  EXPECT_LT(turning.position(55.4)->x(), 30.0);
  EXPECT_GT(braking.position(55.4)->x(), 30.5);
  double furthest = 0.0;
  for (double t = 55.0; t < 60.0; t += 0.05) furthest = std::max(furthest, braking.position(t)->x());
  EXPECT_NEAR(furthest, 34.0, 0.3);
}

TEST(PlannedTrajectory, HoversBetweenActionsAndIsOnTheGroundBeforeAndAfter) {
  const Mission m = fixtures::load(head_on(0.0));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_TRUE(plan);
  const DronePlan& west = plan->plans[0];
  ASSERT_EQ(west.drone_id, "west");
  const PlannedTrajectory track(west, m, m.drones[0].home);
  EXPECT_FALSE(track.position(-1.0));
  // Climbing 10 m from t = 0 in 5 s at 2 m/s and 0.57 s setting off and stopping: at t = 2.5 the plan
  // has it 10 * 2.5 / 5.57 = 4.49 m up.
  ASSERT_TRUE(track.position(2.5));
  EXPECT_NEAR(track.position(2.5)->z(), 10.0 * 2.5 / (5.0 + 2.0 / 3.5), 1e-6);
  // Waiting at the shot's start for GO (t = 40): at x = -30, 10 m up.
  ASSERT_TRUE(track.position(30.0));
  EXPECT_NEAR(track.position(30.0)->x(), -30.0, 1e-6);
  EXPECT_NEAR(track.position(30.0)->z(), 10.0, 1e-6);
  EXPECT_EQ(track.action_at(30.0), "go-to-eastbound");
  // Half-way through the shot: x = -30 + 4 * 7.5 = 0.
  EXPECT_NEAR(track.position(47.5)->x(), 0.0, 1e-6);
  EXPECT_FALSE(track.position(track.end() + 1.0));
}

// Brute force: every pair of planned tracks (each braking out of its shots at `braking`) sampled every
// 10 ms; the intervals closer than `separation`.
struct Interval {
  double start, end, min_distance;
};
std::map<std::pair<std::string, std::string>, std::vector<Interval>> sampled_conflicts(
    const Mission& m, const std::vector<DronePlan>& plans, double separation, double braking) {
  constexpr double kStep = 0.01;
  std::vector<std::pair<std::string, std::vector<std::optional<Vec3>>>> tracks;
  for (const auto& d : m.drones) {
    for (const auto& p : plans) {
      if (p.drone_id != d.id || p.actions.empty()) continue;
      const PlannedTrajectory track(p, m, d.home, braking);
      std::vector<std::optional<Vec3>> samples;
      for (double t = 0.0; t <= track.end() + kStep; t += kStep) samples.push_back(track.position(t));
      tracks.emplace_back(d.id, std::move(samples));
    }
  }
  std::map<std::pair<std::string, std::string>, std::vector<Interval>> out;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      auto& list = out[{tracks[i].first, tracks[j].first}];
      const auto& a = tracks[i].second;
      const auto& b = tracks[j].second;
      bool open = false;
      for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
        const double t = static_cast<double>(k) * kStep;
        const double d = a[k] && b[k] ? (*a[k] - *b[k]).norm() : separation;
        if (d < separation) {
          if (!open) list.push_back({t, t, d});
          open = true;
          list.back().end = t;
          list.back().min_distance = std::min(list.back().min_distance, d);
        } else {
          open = false;
        }
      }
    }
  }
  return out;
}

// The planner's conflicts (a 0.2 s grid) against brute-force sampling of the same plans on random
// crowded missions (4 drones, 10 shots within 25 m): each conflict the brute force finds that lasts a
// grid step is predicted, each predicted one is there, over the same span within a step and as close
// (between samples too).
TEST(PlannedConflicts, AreWhatBruteForceSamplingOfThePlansFinds) {
  std::mt19937 rng(2017);
  int predicted = 0, sampled = 0;
  for (int trial = 0; trial < 6; ++trial) {
    // Arrange
    // Full batteries, so that most shots are flown and the drones meet.
    const Mission m = fixtures::load(
        std::regex_replace(random_mission_text(rng, 4, 10, 2, 25.0), std::regex("battery: [0-9.]+"), "battery: 1.0"));
    PlannerSettings settings = distance_only();
    settings.allow_partial = true;
    const auto plan = plan_mission(m, settings);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    // Act
    const auto truth = sampled_conflicts(m, plan->plans, settings.conflict_separation, conflict_rule(settings).braking);
    // Assert
    for (const auto& [pair, intervals] : truth) {
      for (const auto& b : intervals) {
        if (b.end - b.start < 0.2) continue;  // may fall between two grid samples
        ++sampled;
        const auto found = std::find_if(plan->conflicts.begin(), plan->conflicts.end(), [&](const PlannedConflict& c) {
          return c.first == pair.first && c.second == pair.second && c.start <= b.end && c.end >= b.start;
        });
        ASSERT_NE(found, plan->conflicts.end())
            << pair.first << "/" << pair.second << " from " << b.start << " to " << b.end << " s, trial " << trial;
        EXPECT_NEAR(found->start, b.start, 0.2 + 1e-6);
        EXPECT_NEAR(found->end, b.end, 0.2 + 1e-6);
        // The planner takes each drone straight from one grid sample to the next, so its closest is the
        // brute force's but where a drone turns within a step (at most 5 m/s x 0.2 s = 1 m of its path).
        EXPECT_NEAR(found->min_distance, b.min_distance, 0.25);
      }
    }
    for (const auto& c : plan->conflicts) {
      ++predicted;
      const auto& intervals = truth.at({c.first, c.second});
      EXPECT_TRUE(std::any_of(intervals.begin(), intervals.end(), [&](const Interval& b) {
        return b.start <= c.end + 1e-6 && b.end >= c.start - 1e-6;
      })) << describe(c);
    }
  }
  EXPECT_GE(sampled, 5) << "the random missions should be crowded enough to have conflicts";
  EXPECT_GE(predicted, 5);
}

}  // namespace
}  // namespace cf::planner
