#pragma once
// Finds target-like blobs in a camera image: regions of strongly saturated colour (a high-visibility
// vest, a boat's marker; the simulator's targets) that ground, water and sky do not have. Each blob
// gives its centroid in pixels, its area, its mean hue and a confidence from its size and roundness.
// Which blob is the shooting target is decided by the user of the detections (nearest to where the
// GPS estimate projects, or the largest): the detector knows nothing of targets or missions.
#include <opencv2/core.hpp>
#include <vector>

namespace cf::vision {

struct BlobDetectorSettings {
  double min_saturation = 0.6;  // 0..1 (HSV)
  double min_value = 0.35;      // 0..1
  int min_area = 6;             // pixels
};

struct Blob {
  double u = 0.0;  // centroid, pixels (u right, v down)
  double v = 0.0;
  double area = 0.0;        // pixels
  double hue = 0.0;         // degrees, 0..360
  double confidence = 0.0;  // 0..1
};

// Largest first.
std::vector<Blob> find_blobs(const cv::Mat& bgr, const BlobDetectorSettings& settings);

// The image with each blob marked (a box, a cross at the centroid, its confidence), for pictures.
cv::Mat draw_blobs(const cv::Mat& bgr, const std::vector<Blob>& blobs);

}  // namespace cf::vision
