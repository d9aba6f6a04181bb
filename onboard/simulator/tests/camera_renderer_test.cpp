#include "cf/simulator/camera_renderer.hpp"

#include <gtest/gtest.h>

namespace cf::sim {
namespace {

// Camera 10 m up at the origin, looking east and 45 deg down (x optical axis, y left, z up).
Mat3 east_45_down() {
  return (Eigen::AngleAxisd(deg2rad(45.0), Vec3::UnitY())).toRotationMatrix();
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
