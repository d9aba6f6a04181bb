#include "cf/planner/planner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "cf/common/mission/mission_loader.hpp"
#include "cf/common/planning/path_planner.hpp"
#include "cf/test/support.hpp"
#include "mission_text.hpp"
#include "random_missions.hpp"

namespace cf::planner {
namespace {
using namespace fixtures;  // NOLINT(google-build-using-namespace): this component's test missions

TEST(Planner, ConcurrentShotsGoToDifferentDronesWithTakeOffGoToAndLand) {
  const Mission m = load(mission_text(kTwoDrones, "  - {id: GO, expected_at: 30}\n",
                                      lateral("a", "{event: GO}", 0) + lateral("b", "{event: GO}", 40)));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_NE(plan->shot_drone.at("a"), plan->shot_drone.at("b"));
  for (const auto& p : plan->plans) {
    EXPECT_EQ(kinds(p), (std::vector{ActionKind::TakeOff, ActionKind::GoTo, ActionKind::Shoot, ActionKind::GoTo,
                                     ActionKind::Land}));
    // The go-to ends exactly at the shot's start pose: RT start + 10 m to its right, 5 m up.
    const auto& go = p.actions[1].navigation.waypoints.back();
    const double x0 = p.actions[2].shot.id == "a" ? 0.0 : 40.0;
    EXPECT_NEAR((go - Vec3(x0, -10, 5)).norm(), 0.0, 1e-9);
    EXPECT_EQ(p.actions[2].shot.start_event, "GO");
  }
  EXPECT_EQ(non_conflict_warnings(plan->warnings), std::vector<std::string>{});
}

TEST(Planner, PinsAreRespected) {
  const Mission m = load(mission_text(kTwoDrones, "  - {id: GO, expected_at: 30}\n",
                                      lateral("a", "{event: GO}", 0, ", drone: d2") + lateral("b", "{event: GO}", 40)));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(plan->shot_drone.at("a"), "d2");
  EXPECT_EQ(plan->shot_drone.at("b"), "d1");
}

TEST(Planner, RefusesMoreConcurrentSequencesThanDrones) {
  const Mission m = load(
      mission_text(kTwoDrones, "  - {id: GO, expected_at: 30}\n",
                   lateral("a", "{event: GO}", 0) + lateral("b", "{event: GO}", 40) + lateral("c", "{event: GO}", 80)));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.error().message.find("3 shot sequences on GO fly at once at t~30 s but there are only 2 drones"),
            std::string::npos)
      << plan.error().message;
}

TEST(Planner, SequencesOnOneEventThatFollowEachOtherInTimeNeedOnlyTheDronesFlyingAtOnce) {
  // Arrange: three 10 s shots on GO, the third 12 s after the others end (its delay 22 s): two fly at once.
  const Mission m = load(mission_text(
      kTwoDrones, "  - {id: GO, expected_at: 30}\n",
      lateral("a", "{event: GO}", 0) + lateral("b", "{event: GO}", 40) + lateral("c", "{event: GO, delay: 22}", 80)));
  // Act
  const auto plan = plan_mission(m, PlannerSettings{});
  // Assert: all three are flown, the third by a drone that has finished one of the first two.
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_TRUE(plan->uncovered.empty());
  EXPECT_EQ(plan->shot_drone.size(), 3u);
}

TEST(Planner, WithAllowPartialItFliesWhatItCanAndSaysWhyNotTheRest) {
  const Mission m = load(
      mission_text(kTwoDrones, "  - {id: GO, expected_at: 30}\n",
                   lateral("a", "{event: GO}", 0) + lateral("b", "{event: GO}", 40) + lateral("c", "{event: GO}", 80)));
  PlannerSettings settings;
  settings.allow_partial = true;
  const auto plan = plan_mission(m, settings);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(plan->score.covered_shots, 2);
  ASSERT_EQ(plan->uncovered.size(), 1u);
  const auto& u = plan->uncovered.front();
  // Whichever is left out, each drone is busy with another shot of GO then.
  EXPECT_NE(u.reason.find("d1, at "), std::string::npos) << u.reason;
  EXPECT_NE(u.reason.find("d2, at "), std::string::npos) << u.reason;
  EXPECT_NE(u.reason.find("busy until t="), std::string::npos) << u.reason;
  EXPECT_EQ(plan->shot_drone.count(u.shot_id), 0u);
}

TEST(Planner, RefusesConcurrentSequencesPinnedToTheSameDrone) {
  const Mission m = load(
      mission_text(kTwoDrones, "  - {id: GO, expected_at: 30}\n",
                   lateral("a", "{event: GO}", 0, ", drone: d1") + lateral("b", "{event: GO}", 40, ", drone: d1")));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.error().message.find("d1, at b: busy until t=40 s"), std::string::npos) << plan.error().message;
  EXPECT_NE(plan.error().message.find("d2, at b: pinned to d1"), std::string::npos);
}

TEST(Planner, RefusesWhatTheBatteryCannotFly) {
  const Mission m = load(mission_text("  - {id: d1, home: {x: 0, y: -20}, battery: 0.02}\n",
                                      "  - {id: GO, expected_at: 30}\n", lateral("a", "{event: GO}", 0)));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.error().message.find("battery allows"), std::string::npos) << plan.error().message;
}

TEST(Planner, OneDroneFliesSequentialEventsAndChainedShotsInOrder) {
  const Mission m = load(mission_text(
      "  - {id: d1, home: {x: 0, y: -20}}\n", "  - {id: GO, expected_at: 30}\n  - {id: LATER, expected_at: 200}\n",
      lateral("a", "{event: GO}", 0) + lateral("a2", "{after: a}", 100) + lateral("b", "{event: LATER}", 0)));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  const auto& p = plan->plans.front();
  std::vector<std::string> ids;
  for (const auto& a : p.actions) ids.push_back(a.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"take-off", "go-to-a", "a", "go-to-a2", "a2", "go-to-b", "b", "go-to-home",
                                           "land"}));
  EXPECT_EQ(p.actions[4].shot.start_event, "");  // the chained shot starts when `a` ends
  EXPECT_EQ(p.actions[6].shot.start_event, "LATER");
}

TEST(Planner, AChainedMovingShotGetsARunUpFromBehindItsStartPose) {
  // a2 rides a rail east at 3 m/s from x = 100: with the 3 s run-up its drone waits 3 * 3 / 2 = 4.5 m
  // back along the rail (x = 95.5), 10 m to the right, 5 m up, and the shot starts 3 s after arrival.
  // `a` starts on its event with no delay: no run-up, it waits at its start pose.
  const Mission m = load(mission_text("  - {id: d1, home: {x: 0, y: -20}}\n", "  - {id: GO, expected_at: 30}\n",
                                      lateral("a", "{event: GO}", 0) + lateral("a2", "{after: a}", 100)));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  const auto& p = plan->plans.front();
  ASSERT_EQ(p.actions[3].id, "go-to-a2");
  EXPECT_NEAR((p.actions[3].navigation.waypoints.back() - Vec3(95.5, -10, 5)).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(p.actions[4].run_up, 3.0);
  EXPECT_NEAR(p.actions[4].planned_start, p.actions[3].planned_end + 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(p.actions[2].run_up, 0.0);
  EXPECT_NEAR((p.actions[1].navigation.waypoints.back() - Vec3(0, -10, 5)).norm(), 0.0, 1e-9);
}

TEST(Planner, AnEventShotGetsARunUpOnlyWithinItsDelay) {
  const Mission m = load(mission_text("  - {id: d1, home: {x: 0, y: -20}}\n", "  - {id: GO, expected_at: 30}\n",
                                      lateral("a", "{event: GO, delay: 2}", 0)));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  const auto& p = plan->plans.front();
  EXPECT_DOUBLE_EQ(p.actions[2].run_up, 2.0);  // run-up pose: shot tau -1 s, 3 m back
  EXPECT_NEAR((p.actions[1].navigation.waypoints.back() - Vec3(-3, -10, 5)).norm(), 0.0, 1e-9);
}

TEST(LegTime, CountsSettingOffAndStoppingAndAShortLegThatNeverReachesItsSpeed) {
  // 40 m at 8 m/s with 3.5 m/s^2: 18.3 m of speeding up and slowing down, the rest at speed: 5 s + 8 / 3.5.
  EXPECT_NEAR(start_stop_time(40.0, 8.0, 3.5), 8.0 / 3.5, 1e-12);
  VehicleTiming timing;
  timing.climb_rate = 2.0, timing.acceleration = 3.5;
  EXPECT_NEAR(leg_time(std::vector<Vec3>{{0, 0, 10}, {40, 0, 10}}, 8.0, timing), 5.0 + 8.0 / 3.5, 1e-12);
  // 5 m: half speeding up, half slowing down, 2 sqrt(5 / 3.5) = 2.39 s, which is 1.76 s more than 5 / 8.
  EXPECT_NEAR(start_stop_time(5.0, 8.0, 3.5), 2.0 * std::sqrt(5.0 / 3.5) - 5.0 / 8.0, 1e-12);
  EXPECT_EQ(start_stop_time(0.0, 8.0, 3.5), 0.0);
}

TEST(LegTime, AVehicleThatSettlesSlowlyAtItsGoalTakesItsArrivalDelayMore) {
  // Arrange: the same 40 m leg on a vehicle that takes 1.5 s to settle where it stops.
  VehicleTiming timing;
  timing.climb_rate = 2.0, timing.acceleration = 3.5, timing.arrival_delay = 1.5;
  // Act
  const double t = leg_time(std::vector<Vec3>{{0, 0, 10}, {40, 0, 10}}, 8.0, timing);
  // Assert
  EXPECT_NEAR(t, 5.0 + 8.0 / 3.5 + 1.5, 1e-12);
  timing.arrival_delay = -0.1;
  EXPECT_EQ(check(timing, "t"),
            "t: takeoff_delay, landing_delay, landing_low_altitude and arrival_delay must be 0 or more");
}

// ArduPilot's figures: 4.5 s before it climbs, 2.5 m/s up, 2.2 m/s^2; down at 1.5 m/s to 10 m, 0.5 m/s
// below, 2.5 s from touching down to disarmed.
VehicleTiming ardupilot_like() {
  VehicleTiming t;
  t.takeoff_delay = 4.5, t.climb_rate = 2.5, t.acceleration = 2.2;
  t.landing_speed = 1.5, t.landing_speed_low = 0.5, t.landing_low_altitude = 10.0, t.landing_delay = 2.5;
  return t;
}

TEST(VehicleTiming, TakeOffAndLandingTakeTheVehiclesOwnTime) {
  const VehicleTiming t = ardupilot_like();
  // 10 m up: 4.5 s, 10 / 2.5 s at its climb rate, and 2.5 / 2.2 s to set off and stop.
  EXPECT_NEAR(takeoff_time(t, 10.0), 4.5 + 4.0 + 2.5 / 2.2, 1e-12);
  // From 15 m: 5 m at 1.5 m/s, the last 10 m at 0.5 m/s, then 2.5 s.
  EXPECT_NEAR(landing_time(t, 15.0), 5.0 / 1.5 + 20.0 + 2.5, 1e-12);
  // From 4 m: all of it slowly.
  EXPECT_NEAR(landing_time(t, 4.0), 8.0 + 2.5, 1e-12);
  EXPECT_EQ(check(t, "t"), "");
  VehicleTiming bad = t;
  bad.climb_rate = 0.0;
  EXPECT_EQ(check(bad, "ual.timing.px4"), "ual.timing.px4.climb_rate: 0.000000 (must be above 0)");
}

TEST(Planner, EachDroneIsPlannedWithItsOwnVehicleTiming) {
  // Arrange: two drones, d2's vehicle announced ArduPilot's figures; d1 has the planner's.
  const Mission m = load(
      mission_text(kTwoDrones, "  - {id: GO, expected_at: 60}\n",
                   lateral("a", "{event: GO}", 0, ", drone: d1") + lateral("b", "{event: GO}", 40, ", drone: d2")));
  PlannerSettings s;
  s.drone_timing["d2"] = ardupilot_like();
  // Act
  const auto plan = plan_mission(m, s);
  // Assert: each take-off and landing lasts its own vehicle's time.
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  for (const auto& p : plan->plans) {
    const VehicleTiming& t = s.timing_of(p.drone_id);
    const auto& take_off = p.actions.front();
    const auto& land = p.actions.back();
    ASSERT_EQ(take_off.kind, ActionKind::TakeOff);
    ASSERT_EQ(land.kind, ActionKind::Land);
    EXPECT_NEAR(take_off.planned_end - take_off.planned_start, takeoff_time(t, s.takeoff_altitude), 1e-9) << p.drone_id;
    EXPECT_NEAR(land.planned_end - land.planned_start, landing_time(t, s.takeoff_altitude), 1e-9) << p.drone_id;
  }
  EXPECT_GT(takeoff_time(s.timing_of("d2"), 10.0), takeoff_time(s.timing_of("d1"), 10.0) + 4.0);
}

TEST(Planner, AShotReachedAfterItIsDueIsPlannedWithTheEarliestTimeItsEventMayCome) {
  // Arrange: take-off 10 m at 2 m/s, 5 s, and 2 / 3.5 = 0.57 s to set off and stop at 3.5 m/s^2; then
  // 10.2 m to the start pose at 4 m/s, 2.55 s, and 4 / 3.5 = 1.14 s: at its start at t~9.3 s (and 0.25 s
  // to speed up), 7.5 s after the event's expected time (2 s); on time with the 3 s margin if GO comes at
  // t~12.5 s or later.
  const Mission m = load(mission_text("  - {id: d1, home: {x: 0, y: -20}}\n", "  - {id: GO, expected_at: 2}\n",
                                      lateral("a", "{event: GO}", 0)));
  // Act
  const auto plan = plan_mission(m, PlannerSettings{});
  // Assert
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  ASSERT_EQ(plan->warnings.size(), 1u);
  EXPECT_EQ(plan->warnings[0],
            "d1 reaches the start of a at t~10 s, 7.5 s after it is due (t~2 s: GO expected at t~2 s + 0 s); for a to "
            "start on time with 3 s to spare, GO should come at t~13 s or later");
  // The shot is planned from when d1 is there: the end of its go-to.
  const auto& actions = plan->plans.front().actions;
  EXPECT_DOUBLE_EQ(actions[2].planned_start, actions[1].planned_end);
  EXPECT_NEAR(actions[2].planned_start, 9.5, 0.3);
}

TEST(Planner, RefusesAShotNoDroneReachesWithinTheLateStartLimit) {
  // Arrange: the same, with late starts limited to 3 s.
  const Mission m = load(mission_text("  - {id: d1, home: {x: 0, y: -20}}\n", "  - {id: GO, expected_at: 2}\n",
                                      lateral("a", "{event: GO}", 0)));
  PlannerSettings settings;
  settings.late_start_limit = 3.0;
  // Act
  const auto plan = plan_mission(m, settings);
  // Assert
  ASSERT_FALSE(plan.ok());
  EXPECT_NE(plan.error().message.find("0 of 1 shots can be flown; not covered:\n  sequence [a]"), std::string::npos)
      << plan.error().message;
  EXPECT_NE(plan.error().message.find("d1, at a: reaches its start at t~10 s, 8 s after it is due (t~2 s), later than "
                                      "planner.late_start_limit (3 s)"),
            std::string::npos)
      << plan.error().message;
}

TEST(Planner, DemoMissionPlans) {
  auto load = load_mission_file(test::source("missions/demo.yaml"));
  ASSERT_TRUE(load.mission);
  const auto plan = plan_mission(*load.mission, PlannerSettings{});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_NE(plan->shot_drone.at("overview"), plan->shot_drone.at("side-run"));
  EXPECT_EQ(plan->shot_drone.at("finish-side"), plan->shot_drone.at("overview"));
  EXPECT_EQ(fixtures::non_conflict_warnings(plan->warnings), std::vector<std::string>{});
}

}  // namespace
}  // namespace cf::planner

namespace cf::planner {
namespace {

TEST(Planner, StartPoseOfATargetFollowingShotIsWhereTheTargetWillBe) {
  // The boat leaves x = 0 at 3 m/s on GO (expected at 20 s); a lateral on it starts 10 s after GO.
  const std::string text = R"(cinefleet: 1
mission: {id: t}
origin: {lat: 54.17, lon: 10.13, alt: 0}
drones: [{id: d1, home: {x: 0, y: -60}}]
targets: [{id: boat, sim: {route: [{x: 0, y: 0}, {x: 300, y: 0}], speed: 3, start: {event: GO}}}]
events: [{id: GO, expected_at: 20}]
shots:
  - {id: follow, type: lateral, start: {event: GO, delay: 10}, duration: 20, rt: {mode: actual-target, target: boat},
     st: {type: real, target: boat}, params: {y_0: -40, z_0: 3}}
  - {id: rail, type: lateral, start: {after: follow}, duration: 10, rt: {mode: virtual-path, target: boat,
     path: [{x: 0, y: 10}, {x: 300, y: 10}]}, st: {type: real, target: boat}, params: {y_0: -30, z_0: 3}}
)";
  const Mission m = load(text);
  // follow: at t = 30 the boat is at x = 30, the drone 40 m to its right.
  const Pose start = shot_pose(*m.shot("follow"), m, 30.0, 0.0);
  EXPECT_NEAR((start.position - Vec3(30, -40, 3)).norm(), 0.0, 1e-9);
  // rail: the RT is the boat's projection on the rail y = 10: at t = 50, x = 90.
  const Pose rail = shot_pose(*m.shot("rail"), m, 50.0, 0.0);
  EXPECT_NEAR((rail.position - Vec3(90, -20, 3)).norm(), 0.0, 1e-9);
  const Pose rail_end = shot_pose(*m.shot("rail"), m, 50.0, 10.0);  // moving with the boat's speed
  EXPECT_NEAR(rail_end.position.x(), 120.0, 1e-9);
}

}  // namespace
}  // namespace cf::planner

namespace cf::planner {
namespace {

TEST(Planner, WarnsWhenAShotIsFasterThanItsDrone) {
  // A flyby on a rail at 4 m/s whose x ramps 50 m in 25 s: 6 m/s, the drone does 5.
  const Mission m = load(mission_text(
      "  - {id: d1, home: {x: 0, y: -20}}\n", "  - {id: GO, expected_at: 30}\n",
      "  - {id: fast, type: flyby, start: {event: GO}, duration: 25, rt: {mode: virtual-traj, path: [{x: 0, y: 0}, "
      "{x: 300, y: 0}], speed: 4}, st: {type: virtual}, params: {x_s: -25, x_e: 25, y_0: 10, z_0: 5}}\n"));
  const auto plan = plan_mission(m, PlannerSettings{});
  ASSERT_TRUE(plan.ok());
  EXPECT_NEAR(max_reference_speed(*m.shot("fast"), m, 30.0), 6.0, 1e-6);
  ASSERT_EQ(plan->warnings.size(), 1u);
  EXPECT_NE(plan->warnings[0].find("shot fast needs up to 6.00 m/s but d1 flies at most 5.00 m/s"), std::string::npos)
      << plan->warnings[0];
}

}  // namespace
}  // namespace cf::planner

namespace cf::planner {
namespace {

// Every mission of the original system, imported, is planned with all its shots covered; but
// 15, three 1000 s shots, which no drone of the format's default endurance (1200 s, 20 % reserve) can
// fly: refused, saying so.
TEST(PlannerOnOriginalMissions, EveryImportedMissionIsPlannedWithEveryShotCovered) {
  int planned = 0;
  for (const auto& e : std::filesystem::directory_iterator(CF_MULTIDRONE_DIR)) {
    const auto load = load_mission_file(e.path().string());
    ASSERT_TRUE(load.mission.has_value()) << e.path();
    const auto plan = plan_mission(*load.mission, PlannerSettings{});
    if (e.path().filename().string().rfind("15_", 0) == 0) {
      ASSERT_FALSE(plan.ok());
      EXPECT_NE(plan.error().message.find("needs 1076 s of flight, battery allows 960 s"), std::string::npos)
          << plan.error().message;
      // Drones of 1500 s (`cinefleet import --endurance 1500`) fly it.
      XmlImportOptions longer;
      longer.endurance = 1500;
      std::ifstream in(e.path());
      const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      const auto again = load_mission_xml_text(xml, e.path().string(), longer);
      ASSERT_TRUE(again.mission.has_value());
      EXPECT_TRUE(plan_mission(*again.mission, PlannerSettings{}).ok());
      continue;
    }
    ASSERT_TRUE(plan.ok()) << e.path() << ": " << plan.error().message;
    EXPECT_EQ(plan->shot_drone.size(), load.mission->shots.size()) << e.path();
    ++planned;
  }
  EXPECT_EQ(planned, 20);
}

}  // namespace
}  // namespace cf::planner

namespace cf::planner {
namespace {

// A go-to whose straight line crosses a no-fly zone is planned around it, and so is the way
// home; the detour's time is in the plan (no late-arrival warning with the event at 60 s).
TEST(PlannerWithZones, GoToLegsGoAroundTheNoFlyZone) {
  const auto load = load_mission_file(test::source("tests/missions/no_fly_detour.yaml"));
  ASSERT_TRUE(load.mission.has_value());
  const auto plan = plan_mission(*load.mission, PlannerSettings{});
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_TRUE(plan->warnings.empty()) << plan->warnings.front();
  const auto& actions = plan->plans.at(0).actions;
  const auto& zone = load.mission->map.no_fly_zones.at(0).polygon;  // x in [-15, 15], y in [-20, 20]
  Vec3 at = actions.front().navigation.waypoints.front();           // above home, after the take-off
  int turns = 0;
  for (const auto& a : actions) {
    if (a.kind != ActionKind::GoTo) continue;
    turns += static_cast<int>(a.navigation.waypoints.size()) - 1;
    for (const auto& w : a.navigation.waypoints) {
      // Sample the segment: no point within 3 m of the zone's rectangle.
      for (double f = 0; f <= 1.0; f += 0.01) {
        const Vec3 p = at + f * (w - at);
        const double dx = std::max({-15.0 - p.x(), 0.0, p.x() - 15.0});
        const double dy = std::max({-20.0 - p.y(), 0.0, p.y() - 20.0});
        EXPECT_GE(std::hypot(dx, dy), 3.0 - 1e-6) << a.id << " at " << p.transpose();
      }
      at = w;
    }
  }
  EXPECT_EQ(zone.size(), 4u);
  EXPECT_GE(turns, 4);  // two corners there, two back
  // The drone carries what it needs to land safely on its own: its home, the zone, the fence.
  const auto& safety = plan->plans.at(0).safety;
  ASSERT_EQ(safety.landing_sites.size(), 1u);
  EXPECT_NEAR((safety.landing_sites[0] - load.mission->drones[0].home).norm(), 0.0, 1e-9);
  EXPECT_EQ(safety.no_fly_zones.size(), 1u);
  EXPECT_EQ(safety.geofence.size(), 4u);
}

// A bridge's deck from 20 to 24 m spans the whole fenced field; the shot waits at 30 m beyond
// it. In 2-D (heights linear from end to end) the deck walls the start off; in 3-D the drone passes under
// the deck (3 m below its floor) or over it (3 m above its ceiling).
TEST(PlannerWithZones, AGoToPassesUnderOrOverABridgeTheTwoDimensionalPlannerCannotGoRound) {
  // Arrange
  const Mission m = fixtures::load(
      "cinefleet: 1\nmission: {id: bridge}\norigin: {lat: 54.17, lon: 10.13, alt: 0}\n"
      "map:\n  geofence: [{x: -60, y: -60}, {x: 60, y: -60}, {x: 60, y: 60}, {x: -60, y: 60}]\n"
      "  no_fly_zones:\n    - {id: deck, box: {center: {x: 0, y: 0}, length: 200, width: 10}, floor: 20, ceiling: 24}\n"
      "drones:\n  - {id: d1, home: {x: 0, y: -40}, max_speed: 5}\nevents:\n  - {id: GO, expected_at: 120}\n"
      "shots:\n  - {id: view, type: static, start: {event: GO}, duration: 5, st: {type: none},\n"
      "     rt: {mode: virtual-traj, path: [{x: 0, y: 40}], heading: 90},\n"
      "     params: {z_0: 30, pan_s: 0, tilt_s: 10, pan_e: 0, tilt_e: 10}}\n");
  PathPlannerSettings margin{3.0};
  const AirspaceMap air(m.map, margin);
  ASSERT_FALSE(air.plan({0, -40, 10}, {0, 40, 30}).ok());
  // Act
  const auto plan = plan_mission(m, PlannerSettings{});
  // Assert
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  const auto& actions = plan->plans.at(0).actions;
  ASSERT_GE(actions.size(), 2u);
  ASSERT_EQ(actions[1].id, "go-to-view");
  Vec3 at = actions[0].navigation.waypoints.back();
  bool passed = false;
  for (const auto& w : actions[1].navigation.waypoints) {
    EXPECT_TRUE(air.segment_is_free(at, w)) << at.transpose() << " -> " << w.transpose();
    for (double f = 0; f <= 1.0; f += 0.01) {
      const Vec3 p = at + f * (w - at);
      // 3 m from the deck (|y| <= 5, 20 <= z <= 24, across the whole field) in the y-z plane.
      const double dy = std::max(std::abs(p.y()) - 5.0, 0.0), dz = std::max({20.0 - p.z(), 0.0, p.z() - 24.0});
      EXPECT_GE(std::hypot(dy, dz), 3.0 - 1e-3) << "through the deck at " << p.transpose();
      passed = passed || std::abs(p.y()) <= 5.0;
    }
    at = w;
  }
  EXPECT_TRUE(passed);
  EXPECT_NEAR((at - Vec3(0, 40, 30)).norm(), 0.0, 1e-6);
  // The leg's time counts the 20 m climb at 2 m/s (10 s) where it is steeper than the 4 m/s flight.
  EXPECT_GE(actions[1].planned_end - actions[1].planned_start, 10.0);
}

}  // namespace
}  // namespace cf::planner

namespace cf::planner {
namespace {

std::string random_instance(std::mt19937& rng) {
  const int drones = 1 + static_cast<int>(rng() % 4), shots = 2 + static_cast<int>(rng() % 7);
  return random_mission_text(rng, drones, shots, 2 + static_cast<int>(rng() % 2));
}

// Every assignment (each sequence to a drone or to none), scored by the same rules: the best of them.
AssignmentScore brute_force(const AssignmentProblem& problem, std::size_t sequences, int drones) {
  std::vector<int> a(sequences, -1);
  AssignmentScore best{-1, 0, 0};
  while (true) {
    if (const auto s = problem.score(a); s && (best.covered_shots < 0 || s->better_than(best))) best = *s;
    std::size_t k = 0;
    while (k < a.size() && ++a[k] == drones) a[k++] = -1;
    if (k == a.size()) break;
  }
  return best;
}

TEST(PlannerOptimality, MatchesTheExhaustiveOptimumOnFiftyRandomSmallInstances) {
  std::mt19937 rng(2026);
  PlannerSettings settings;
  settings.allow_partial = true;
  int partial = 0, instances = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const auto load = load_mission_text(random_instance(rng), "random.yaml");
    ASSERT_TRUE(load.mission.has_value()) << (load.diagnostics.empty() ? "" : load.diagnostics[0].str());
    const Mission& m = *load.mission;
    const PlanningInput in = planning_input(m, settings);
    const AssignmentProblem problem(m, settings, in.sequences, in.start_pose, in.end_pose);
    const AssignmentScore best = brute_force(problem, in.sequences.size(), static_cast<int>(m.drones.size()));
    const auto plan = plan_mission(m, settings);
    ++instances;
    if (best.covered_shots == 0) {
      EXPECT_FALSE(plan.ok()) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(plan.ok()) << "trial " << trial << ": " << plan.error().message;
    EXPECT_TRUE(plan->optimal);
    EXPECT_EQ(plan->score.covered_shots, best.covered_shots) << "trial " << trial;
    EXPECT_EQ(plan->score.late, best.late) << "trial " << trial;
    EXPECT_NEAR(plan->score.flight_time, best.flight_time, 1e-6) << "trial " << trial;
    // The plan's own assignment scores what it says.
    const auto again = problem.score(plan->assignment);
    ASSERT_TRUE(again.has_value());
    EXPECT_NEAR(again->flight_time, plan->score.flight_time, 1e-9);
    if (!plan->uncovered.empty()) ++partial;
  }
  EXPECT_EQ(instances, 50);
  EXPECT_GE(partial, 5);  // the instances really constrain: some shots cannot be covered
}

}  // namespace
}  // namespace cf::planner
