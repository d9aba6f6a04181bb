#pragma once
// The visual detector component of one drone: its camera's images in, the target-like blobs found in
// each out (with the image's time, intrinsics and camera pose, so a blob is a line of sight).
#include <memory>

#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/visual_detector/blob_detector.hpp"

namespace cf::vision {

class VisualDetectorComponent final : public Component {
 public:
  VisualDetectorComponent(ComponentContext& ctx, std::string drone_id, std::string snapshot)
      : ctx_(ctx), drone_id_(std::move(drone_id)), snapshot_(std::move(snapshot)) {}
  Status configure() override;
  Status activate() override { return {}; }
  void deactivate() override;

 private:
  void on_image(const msg::CameraImage& image);

  ComponentContext& ctx_;
  std::string drone_id_;
  std::string snapshot_;  // PNG of the best frame with a detection, drawn (empty: none)
  double snapshot_score_ = 0.0;
  double snapshot_time_ = -1e9;
  BlobDetectorSettings settings_;
  std::uint64_t undecodable_ = 0;
  std::uint64_t images_ = 0;

  // Reads
  std::unique_ptr<Reader<msg::CameraImage>> camera_image_in_;
  // Writes
  std::unique_ptr<Writer<msg::ImageDetections>> image_detections_out_;
};

}  // namespace cf::vision
