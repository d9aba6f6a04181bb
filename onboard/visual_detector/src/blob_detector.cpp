#include "cf/visual_detector/blob_detector.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace cf::vision {

std::vector<Blob> find_blobs(const cv::Mat& bgr, const BlobDetectorSettings& settings) {
  std::vector<Blob> out;
  if (bgr.empty() || bgr.type() != CV_8UC3) return out;
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV_FULL);  // hue 0..255 for 0..360 deg
  cv::Mat mask;
  cv::inRange(hsv, cv::Scalar(0, settings.min_saturation * 255.0, settings.min_value * 255.0),
              cv::Scalar(255, 255, 255), mask);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  for (int i = 1; i < n; ++i) {  // 0 is the background
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < settings.min_area) continue;
    Blob b;
    b.u = centroids.at<double>(i, 0);
    b.v = centroids.at<double>(i, 1);
    b.area = area;
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    const cv::Mat mine = labels(box) == i;
    b.hue = cv::mean(hsv(box), mine)[0] * 360.0 / 256.0;
    // A disc fills pi/4 of its box; size saturates the confidence at 50 pixels.
    const double fill = area / static_cast<double>(box.area());
    const double roundness =
        std::clamp(1.0 - std::abs(fill - (3.14159265358979 / 4.0)) / (3.14159265358979 / 4.0), 0.0, 1.0);
    b.confidence = roundness * std::min(1.0, area / 50.0);
    out.push_back(b);
  }
  std::sort(out.begin(), out.end(), [](const Blob& a, const Blob& b) { return a.area > b.area; });
  return out;
}

cv::Mat draw_blobs(const cv::Mat& bgr, const std::vector<Blob>& blobs) {
  cv::Mat img = bgr.clone();
  for (const auto& b : blobs) {
    const double r = std::sqrt(b.area / 3.14159) + 4.0;
    const cv::Point c(static_cast<int>(std::lround(b.u)), static_cast<int>(std::lround(b.v)));
    cv::rectangle(img,
                  cv::Rect(c.x - static_cast<int>(r), c.y - static_cast<int>(r), static_cast<int>(2 * r),
                           static_cast<int>(2 * r)),
                  cv::Scalar(255, 255, 255), 1);
    cv::drawMarker(img, c, cv::Scalar(255, 255, 255), cv::MARKER_CROSS, 10, 1);
    cv::putText(img, cv::format("%.2f", b.confidence), {c.x + static_cast<int>(r) + 2, c.y}, cv::FONT_HERSHEY_SIMPLEX,
                0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace cf::vision
