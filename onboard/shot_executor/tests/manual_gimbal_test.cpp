// The director's hand on the gimbal: its rates replace the shot's while held and fresh, the lens follows
// the director's zoom and focus, and on release (or silence) the shot's lens comes back.
#include "cf/shot_executor/manual_gimbal.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cf::executor {
namespace {

// The shot's outputs of one step: a gimbal rate and, when asked, its camera request.
ExecutorOutputs shot_step(bool with_camera = false) {
  ExecutorOutputs out;
  out.gimbal_rate = Vec3(0.1, 0.2, 0.3);
  if (with_camera) out.camera = CameraRequest{true, 2.0, true, 100, WhiteBalance::Auto, "track-1"};
  return out;
}

GimbalHand hand(double pan, double tilt, double zoom = 3.0, bool autofocus = false) {
  return {true, pan, tilt, zoom, autofocus, "dashboard 127.0.0.1"};
}

// A camera looking east and 90 deg turned to the north: its left axis (y) is west, -x of ENU.
Mat3 camera_looking_north() {
  Mat3 c;
  c.col(0) = Vec3(0, 1, 0);   // optical axis north
  c.col(1) = Vec3(-1, 0, 0);  // left: west
  c.col(2) = Vec3(0, 0, 1);
  return c;
}

TEST(ManualGimbal, PansAboutTheVerticalAndTiltsAboutTheCamerasLeftAxisWhileHeld) {
  // Arrange: the shot asked for zoom 2, recording track-1; the director takes the gimbal.
  ManualGimbal manual(1.0);
  auto first = shot_step(true);
  manual.apply(camera_looking_north(), 0.0, first);
  manual.on_hand(hand(0.5, 0.2), 0.1);
  // Act
  auto out = shot_step();
  manual.apply(camera_looking_north(), 0.12, out);
  // Assert: pan 0.5 rad/s about up, tilt 0.2 about west (-x); the lens is the director's, still recording.
  ASSERT_TRUE(out.gimbal_rate);
  EXPECT_NEAR(out.gimbal_rate->x(), -0.2, 1e-12);
  EXPECT_NEAR(out.gimbal_rate->y(), 0.0, 1e-12);
  EXPECT_NEAR(out.gimbal_rate->z(), 0.5, 1e-12);
  ASSERT_TRUE(out.camera);
  EXPECT_DOUBLE_EQ(out.camera->zoom, 3.0);
  EXPECT_FALSE(out.camera->autofocus);
  EXPECT_TRUE(out.camera->recording);
  EXPECT_EQ(out.camera->shot_id, "track-1");
  EXPECT_TRUE(manual.held());
  ASSERT_EQ(out.notes.size(), 1u);
  EXPECT_NE(out.notes[0].find("by hand (dashboard 127.0.0.1): zoom 3.00, manual focus"), std::string::npos);
}

TEST(ManualGimbal, TiltingDownLowersTheOpticalAxis) {
  // Arrange: a level camera looking east, tilted down by hand for 0.1 s at 1 rad/s.
  ManualGimbal manual(1.0);
  manual.on_hand(hand(0.0, 1.0), 0.0);
  auto out = shot_step();
  // Act
  manual.apply(Mat3::Identity(), 0.0, out);
  const Vec3 axis_after =
      Eigen::AngleAxisd(out.gimbal_rate->norm() * 0.1, out.gimbal_rate->normalized()) * Vec3::UnitX();
  // Assert: the optical axis points 0.1 rad below the horizon.
  EXPECT_NEAR(std::asin(-axis_after.z()), 0.1, 1e-9);
}

TEST(ManualGimbal, HandingBackRestoresTheShotsLensAndLetsTheShotsRatesThrough) {
  // Arrange: held at zoom 3 while the shot wants 2.
  ManualGimbal manual(1.0);
  auto first = shot_step(true);
  manual.apply(Mat3::Identity(), 0.0, first);
  manual.on_hand(hand(0.5, 0.0), 0.1);
  auto held = shot_step();
  manual.apply(Mat3::Identity(), 0.12, held);
  // Act: released.
  manual.on_hand({false, 0, 0, 1, true, "dashboard 127.0.0.1"}, 0.5);
  auto back = shot_step();
  manual.apply(Mat3::Identity(), 0.52, back);
  auto after = shot_step();
  manual.apply(Mat3::Identity(), 0.54, after);
  // Assert: the shot's rate and zoom 2 again, one note, and nothing more once handed back.
  EXPECT_FALSE(manual.held());
  ASSERT_TRUE(back.gimbal_rate);
  EXPECT_EQ(*back.gimbal_rate, Vec3(0.1, 0.2, 0.3));
  ASSERT_TRUE(back.camera);
  EXPECT_DOUBLE_EQ(back.camera->zoom, 2.0);
  EXPECT_TRUE(back.camera->autofocus);
  ASSERT_EQ(back.notes.size(), 1u);
  EXPECT_NE(back.notes[0].find("handed back by dashboard 127.0.0.1"), std::string::npos);
  EXPECT_FALSE(after.camera);
  EXPECT_TRUE(after.notes.empty());
}

TEST(ManualGimbal, TheShotTakesTheGimbalBackWhenTheDirectorFallsSilent) {
  // Arrange: held; the last word at t=1.0, the timeout 1 s.
  ManualGimbal manual(1.0);
  manual.on_hand(hand(0.5, 0.0), 1.0);
  auto still_held = shot_step();
  // Act
  manual.apply(Mat3::Identity(), 1.99, still_held);
  auto silent = shot_step();
  manual.apply(Mat3::Identity(), 2.01, silent);
  // Assert
  EXPECT_NEAR(still_held.gimbal_rate->z(), 0.5, 1e-12);
  EXPECT_EQ(*silent.gimbal_rate, Vec3(0.1, 0.2, 0.3));
  EXPECT_FALSE(manual.held());
  ASSERT_EQ(silent.notes.size(), 1u);
  EXPECT_NE(silent.notes[0].find("no word from dashboard 127.0.0.1 for 1.0 s"), std::string::npos);
}

TEST(ManualGimbal, ANewZoomWhileHeldIsSentOnceAndARepeatedSampleSendsNothing) {
  // Arrange
  ManualGimbal manual(1.0);
  manual.on_hand(hand(0.0, 0.0, 3.0), 0.0);
  auto taken = shot_step();
  manual.apply(Mat3::Identity(), 0.0, taken);
  // Act
  manual.on_hand(hand(0.0, 0.0, 3.0), 0.2);
  auto same = shot_step();
  manual.apply(Mat3::Identity(), 0.2, same);
  manual.on_hand(hand(0.0, 0.0, 5.0), 0.4);
  auto zoomed = shot_step();
  manual.apply(Mat3::Identity(), 0.4, zoomed);
  // Assert
  ASSERT_TRUE(taken.camera);
  EXPECT_FALSE(same.camera);
  ASSERT_TRUE(zoomed.camera);
  EXPECT_DOUBLE_EQ(zoomed.camera->zoom, 5.0);
}

}  // namespace
}  // namespace cf::executor
