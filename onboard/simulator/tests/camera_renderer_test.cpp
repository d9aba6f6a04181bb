#include "cf/simulator/camera_renderer.hpp"

#include <gtest/gtest.h>

namespace cf::sim {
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

TEST(CameraRender, SkyAboveTheHorizonGroundBelowAndTheTargetWhereItProjects) {
  const CameraIntrinsics k = intrinsics_for_zoom(1.0);
  const Vec3 eye(0, 0, 10);
  const Mat3 cam = east_45_down();
  const TargetAppearance boat{Vec3(14, -2, 0), 1.0, target_colour(0)};
  const cv::Mat img = render_view(k, cam, eye, {boat});
  ASSERT_EQ(img.cols, 640);
  ASSERT_EQ(img.rows, 480);
  const auto at = [&](const Vec2& p) { return img.at<cv::Vec3b>(static_cast<int>(p.y()), static_cast<int>(p.x())); };
  const auto c = project(k, cam, eye, boat.position);
  ASSERT_TRUE(c);
  const cv::Vec3b target = at(*c);
  EXPECT_EQ(target[0], 0);  // the palette's first colour, BGR (0, 110, 255)
  EXPECT_EQ(target[2], 255);
  // 45 deg down, the horizon (fy * tan 45 = 381 px above the centre) is off the top of the image. A
  // camera 10 deg down has it 10 deg above its axis, at v = 240 - fy tan 10 deg = 172.7: sky above.
  const Mat3 ten_down = Eigen::AngleAxisd(deg2rad(10.0), Vec3::UnitY()).toRotationMatrix();
  const cv::Mat view = render_view(k, ten_down, eye, {});
  const double horizon_v = 240.0 - k.fy * std::tan(deg2rad(10.0));  // 172.7
  EXPECT_EQ(view.at<cv::Vec3b>(static_cast<int>(horizon_v) - 5, 320), cv::Vec3b(235, 206, 160));
  EXPECT_NE(view.at<cv::Vec3b>(static_cast<int>(horizon_v) + 5, 320), cv::Vec3b(235, 206, 160));
}

}  // namespace
}  // namespace cf::sim
