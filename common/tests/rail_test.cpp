#include "cf/common/shots/rail.hpp"

#include <gtest/gtest.h>

namespace cf {
namespace {

TEST(Rail, BentRailHonoursTheIntermediateWaypoint) {
  // Arrange: an L: 30 m east then 40 m north.
  const Rail rail({{0, 0, 0}, {30, 0, 0}, {30, 40, 0}});
  // Act / Assert
  EXPECT_DOUBLE_EQ(rail.length(), 70.0);
  EXPECT_TRUE(rail.point_at(30.0).isApprox(Vec3(30, 0, 0)));
  EXPECT_TRUE(rail.point_at(50.0).isApprox(Vec3(30, 20, 0)));
  EXPECT_NEAR(rail.heading_at(10.0), 0.0, 1e-12);
  EXPECT_NEAR(rail.heading_at(31.0), kPi / 2, 1e-12);
}

TEST(Rail, ClampsBeyondBothEnds) {
  const Rail rail({{0, 0, 0}, {10, 0, 0}});
  EXPECT_TRUE(rail.point_at(-5).isApprox(Vec3(0, 0, 0)));
  EXPECT_TRUE(rail.point_at(15).isApprox(Vec3(10, 0, 0)));
}

TEST(Rail, OnePointRailUsesTheStaticHeading) {
  const Rail rail({{5, 5, 0}}, deg2rad(90));
  EXPECT_DOUBLE_EQ(rail.length(), 0.0);
  EXPECT_NEAR(rail.heading_at(0), kPi / 2, 1e-12);
}

TEST(Rail, ProjectFindsArcLengthOfClosestPoint) {
  const Rail rail({{0, 0, 0}, {30, 0, 0}, {30, 40, 0}});
  EXPECT_NEAR(rail.project(Vec3(12, 3, 0)), 12.0, 1e-9);
  EXPECT_NEAR(rail.project(Vec3(33, 10, 0)), 40.0, 1e-9);
}

}  // namespace
}  // namespace cf
