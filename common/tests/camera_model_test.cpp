#include "cf/common/shots/camera_model.hpp"

#include <gtest/gtest.h>

namespace cf {
namespace {

// Camera 10 m up at the origin, looking east and 45 deg down (x optical axis, y left, z up).
Mat3 east_45_down() {
  return (Eigen::AngleAxisd(deg2rad(45.0), Vec3::UnitY())).toRotationMatrix();
}

TEST(CameraIntrinsics, ZoomNarrowsTheFieldOfView) {
  // 80 deg wide at zoom 1: fx = 320 / tan 40 deg = 381.4; at zoom 2, tan(half) halves: fx doubles.
  EXPECT_NEAR(intrinsics_for_zoom(1.0).fx, 320.0 / std::tan(deg2rad(40.0)), 1e-9);
  EXPECT_NEAR(intrinsics_for_zoom(2.0).fx, 2.0 * intrinsics_for_zoom(1.0).fx, 1e-9);
}

TEST(CameraProjection, ThePointOnTheOpticalAxisIsTheImageCentreAndLeftIsLeft) {
  const CameraIntrinsics k = intrinsics_for_zoom(1.0);
  const Vec3 eye(0, 0, 10);
  const Mat3 cam = east_45_down();
  const auto centre = project(k, cam, eye, Vec3(10, 0, 0));  // 45 deg down, 10 m east
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 320.0, 1e-9);
  EXPECT_NEAR(centre->y(), 240.0, 1e-9);
  const auto left = project(k, cam, eye, Vec3(10, 1, 0));  // 1 m north = left of an east-looking camera
  ASSERT_TRUE(left);
  EXPECT_LT(left->x(), 320.0);
  EXPECT_FALSE(project(k, cam, eye, Vec3(-10, 0, 10)));  // behind
  // line_of_sight inverts project.
  const Vec3 los = line_of_sight(k, cam, *left);
  EXPECT_NEAR(rad2deg(angle_between(los, Vec3(10, 1, -10))), 0.0, 1e-9);
}

TEST(CameraModel, TheCentralThirdIsTheMiddleCellOfAThreeByThreeGrid) {
  const CameraIntrinsics k = intrinsics_for_zoom(1.0);  // 640 x 480: |u - 320| <= 106.7, |v - 240| <= 80
  EXPECT_TRUE(in_central_third(k, Vec2(320, 240)));
  EXPECT_TRUE(in_central_third(k, Vec2(426, 319)));
  EXPECT_FALSE(in_central_third(k, Vec2(427, 240)));
  EXPECT_FALSE(in_central_third(k, Vec2(320, 321)));
}

}  // namespace
}  // namespace cf
