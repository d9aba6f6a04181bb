#include "cf/simulator/world.hpp"

#include <gtest/gtest.h>

namespace cf::sim {
namespace {

Mission one_target_mission() {
  Mission m;
  m.id = "one-target";
  TargetSpec t;
  t.id = "runner";
  t.has_sim = true;
  t.route = {{0, 0, 0}, {100, 0, 0}};
  t.speed = 2.0;
  t.gps_noise = 0.0;
  m.targets.push_back(t);
  return m;
}

// Steps the world at 100 Hz for `seconds` and collects what its GPS devices deliver.
std::vector<TargetFix> fly(SimWorld& world, double seconds) {
  std::vector<TargetFix> fixes;
  for (int i = 1; i <= static_cast<int>(seconds * 100); ++i) {
    const double now = i * 0.01;
    world.step(now, 0.01);
    for (const auto& f : world.deliver_fixes(now)) fixes.push_back(f);
  }
  return fixes;
}

TEST(SimWorld, TheTargetsGpsDevicesDeliverTheirFixesAtTheirRate) {
  // Arrange
  SimSettings s;  // 10 Hz, 100 ms late
  SimWorld world(one_target_mission(), s);
  // Act
  const auto fixes = fly(world, 2.0);
  // Assert: one fix every 0.1 s (within the 10 ms step it falls on), from the first step: 19 or 20
  // delivered by t = 2 s (each 0.1 s after it was taken), each on the route at 2 m/s from the start.
  ASSERT_GE(fixes.size(), 19u);
  ASSERT_LE(fixes.size(), 20u);
  EXPECT_NEAR(fixes.front().fix.taken_at, 0.01, 1e-9);
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    EXPECT_EQ(fixes[i].target_id, "runner");
    EXPECT_NEAR(fixes[i].fix.position.x(), 2.0 * fixes[i].fix.taken_at, 1e-9);
    if (i > 0) {
      EXPECT_NEAR(fixes[i].fix.taken_at - fixes[i - 1].fix.taken_at, 0.1, 0.0101);
    }
  }
}

TEST(SimWorld, ASimulatorThatIsNotTheTargetsDevicesMovesThemButTakesNoFixes) {
  // Arrange: a drone host's simulator (its camera films the targets; the ground's takes their fixes)
  SimSettings s;
  s.target_devices = false;
  SimWorld world(one_target_mission(), s);
  // Act
  const auto fixes = fly(world, 2.0);
  // Assert
  EXPECT_TRUE(fixes.empty());
  EXPECT_NEAR(world.targets()[0].position(2.0).x(), 4.0, 1e-9);
}

}  // namespace
}  // namespace cf::sim
