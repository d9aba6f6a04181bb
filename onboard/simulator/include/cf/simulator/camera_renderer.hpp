#pragma once
// What a drone's camera sees, drawn with OpenCV: sky, a ground plane with a 5 m grid (so motion and
// attitude show), and each target as a saturated coloured disc facing the camera, all projected through the
// true camera pose (position and gimbal attitude) with a pinhole model whose field of view follows the zoom.
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "cf/common/shots/camera_model.hpp"

namespace cf::sim {

struct TargetAppearance {
  Vec3 position = Vec3::Zero();    // the disc's centre: where the target (its GPS device) is
  double radius = 1.0;             // m
  cv::Scalar colour{0, 110, 255};  // BGR
};

// The targets' colours, by index: distinct, saturated hues that the ground and the sky never have.
cv::Scalar target_colour(std::size_t index);

cv::Mat render_view(const CameraIntrinsics& k, const Mat3& camera, const Vec3& position,
                    const std::vector<TargetAppearance>& targets);

}  // namespace cf::sim
