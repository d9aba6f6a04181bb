#include "cf/components/convert.hpp"

#include <gtest/gtest.h>

namespace cf {
namespace {

TEST(Convert, PlanSurvivesTheWireWithEveryShotAttribute) {
  // Arrange
  DronePlan plan;
  plan.drone_id = "drone7";
  plan.mission_id = "m";
  plan.revision = 3;
  plan.origin = {54.17, 10.13, 2.0};
  PlannedAction go;
  go.index = 0;
  go.id = "go-to-0";
  go.kind = ActionKind::GoTo;
  go.navigation.waypoints = {{10, 20, 15}};
  go.navigation.yaw = 1.0;
  PlannedAction shoot;
  shoot.index = 1;
  shoot.id = "lat";
  shoot.kind = ActionKind::Shoot;
  shoot.shot.id = "lat";
  shoot.shot.type = ShotType::Orbit;
  shoot.shot.framing = Framing::CloseUp;
  shoot.shot.start_event = "GO";
  shoot.shot.start_delay = 1.5;
  shoot.shot.duration = 12;
  shoot.shot.rt_mode = RtMode::VirtualPath;
  shoot.shot.rt_path = {{0, 0, 0}, {100, -50, 3}};
  shoot.shot.rt_target = "boat";
  shoot.shot.st_type = StType::Real;
  shoot.shot.st_target = "boat";
  shoot.shot.params.r_0 = 20;
  shoot.shot.params.angular_speed = -4.5;
  plan.actions = {go, shoot};
  plan.safety.landing_sites = {{0, -20, 0}, {50, 60, 0}};
  plan.safety.no_fly_zones = {{"z", {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}}, 0.0, 40.0}};
  plan.safety.geofence = {{-100, -100, 0}, {100, -100, 0}, {100, 100, 0}};
  // Act
  const DronePlan back = convert::from_msg(convert::to_msg(plan));
  // Assert
  ASSERT_EQ(back.actions.size(), 2u);
  EXPECT_EQ(back.drone_id, "drone7");
  EXPECT_EQ(back.revision, 3u);
  EXPECT_NEAR((back.actions[0].navigation.waypoints[0] - Vec3(10, 20, 15)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(*back.actions[0].navigation.yaw, 1.0, 1e-12);
  const ShotSpec& s = back.actions[1].shot;
  EXPECT_EQ(s.type, ShotType::Orbit);
  EXPECT_EQ(s.framing, Framing::CloseUp);
  EXPECT_EQ(s.rt_mode, RtMode::VirtualPath);
  EXPECT_EQ(s.st_type, StType::Real);
  EXPECT_EQ(s.start_event, "GO");
  EXPECT_DOUBLE_EQ(s.start_delay, 1.5);
  EXPECT_EQ(s.rt_target, "boat");
  EXPECT_NEAR((s.rt_path[1] - Vec3(100, -50, 3)).norm(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.params.angular_speed, -4.5);
  // The safety map, for landing without the ground.
  ASSERT_EQ(back.safety.landing_sites.size(), 2u);
  EXPECT_NEAR((back.safety.landing_sites[1] - Vec3(50, 60, 0)).norm(), 0.0, 1e-6);
  ASSERT_EQ(back.safety.no_fly_zones.size(), 1u);
  EXPECT_NEAR((back.safety.no_fly_zones[0].polygon[2] - Vec3(10, 10, 0)).norm(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(back.safety.no_fly_zones[0].ceiling, 40.0);
  EXPECT_EQ(back.safety.geofence.size(), 3u);
}

TEST(Convert, PlanWithANonFiniteSafetyMapIsRejected) {
  DronePlan plan;
  plan.drone_id = "d";
  plan.safety.landing_sites = {{std::nan(""), 0, 0}};
  EXPECT_EQ(convert::check(convert::to_msg(plan)), "non-finite landing site");
}

TEST(Convert, PlanWithNonFiniteWaypointIsRejected) {
  DronePlan plan;
  plan.drone_id = "d";
  PlannedAction go;
  go.kind = ActionKind::GoTo;
  go.navigation.waypoints = {{std::nan(""), 0, 0}};
  plan.actions = {go};
  EXPECT_NE(convert::check(convert::to_msg(plan)), "");
}

}  // namespace
}  // namespace cf
