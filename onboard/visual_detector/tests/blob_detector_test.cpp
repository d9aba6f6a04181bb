#include "cf/visual_detector/blob_detector.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace cf::vision {
namespace {

cv::Mat scene() {
  // Dull ground and sky, as the simulator's; an orange disc of radius 10 at (200, 150) and a small
  // magenta one of radius 4 at (500, 300).
  cv::Mat img(480, 640, CV_8UC3, cv::Scalar(70, 115, 85));
  img.rowRange(0, 100).setTo(cv::Scalar(235, 206, 160));
  cv::circle(img, {200, 150}, 10, cv::Scalar(0, 110, 255), cv::FILLED);
  cv::circle(img, {500, 300}, 4, cv::Scalar(255, 0, 200), cv::FILLED);
  return img;
}

TEST(BlobDetector, FindsSaturatedDiscsAtTheirCentresLargestFirst) {
  const auto blobs = find_blobs(scene(), BlobDetectorSettings{});
  ASSERT_EQ(blobs.size(), 2u);  // the ground and the sky are not blobs
  EXPECT_NEAR(blobs[0].u, 200.0, 0.1);
  EXPECT_NEAR(blobs[0].v, 150.0, 0.1);
  EXPECT_NEAR(blobs[0].area, 3.14159 * 100, 30.0);  // pi r^2 with r = 10, to the pixel grid
  EXPECT_NEAR(blobs[0].hue, 25.9, 3.0);             // orange BGR (0, 110, 255): 60 * 110 / 255 = 25.9 deg
  EXPECT_GT(blobs[0].confidence, 0.9);
  EXPECT_NEAR(blobs[1].u, 500.0, 0.1);
  EXPECT_NEAR(blobs[1].hue, 287.1, 3.0);                // BGR (255, 0, 200): 240 + 60 * 200 / 255 = 287.1 deg
  EXPECT_LT(blobs[1].confidence, blobs[0].confidence);  // 49 pixels vs 50 for full confidence, less round
}

TEST(BlobDetector, NothingInAnEmptyOrForeignImage) {
  EXPECT_TRUE(find_blobs(cv::Mat(), BlobDetectorSettings{}).empty());
  EXPECT_TRUE(find_blobs(cv::Mat(10, 10, CV_8UC1, cv::Scalar(255)), BlobDetectorSettings{}).empty());
  const cv::Mat dull(480, 640, CV_8UC3, cv::Scalar(70, 115, 85));
  EXPECT_TRUE(find_blobs(dull, BlobDetectorSettings{}).empty());
}

TEST(BlobDetector, AThinStreakIsLessConfidentThanADisc) {
  cv::Mat img(100, 100, CV_8UC3, cv::Scalar(70, 115, 85));
  cv::line(img, {10, 10}, {90, 90}, cv::Scalar(0, 110, 255), 2);
  const auto blobs = find_blobs(img, BlobDetectorSettings{});
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_LT(blobs[0].confidence, 0.5);
}

}  // namespace
}  // namespace cf::vision
