#include "visual_detector_component.hpp"

#include <cmath>
#include <opencv2/imgcodecs.hpp>

namespace cf::vision {

Status VisualDetectorComponent::configure() {
  ConfigReader r(ctx_.config);
  settings_.min_saturation = r.get<double>("visual_detector.min_saturation");
  settings_.min_value = r.get<double>("visual_detector.min_value");
  settings_.min_area = r.get<int>("visual_detector.min_area");
  if (auto st = r.status(); !st) return st;
  auto& p = ctx_.participant;
  image_detections_out_ = std::make_unique<Writer<msg::ImageDetections>>(p, topics::image_detections.on(drone_id_));
  camera_image_in_ = std::make_unique<Reader<msg::CameraImage>>(
      p, topics::camera_image.on(drone_id_), ctx_.loop, [this](const msg::CameraImage& m) { on_image(m); },
      // Decoding and searching an image may take longer than the next one takes to come (a loaded CPU,
      // a fast clock): the newest frame is searched, older ones skipped, so detections stay fresh.
      ReaderOptions<msg::CameraImage>{[](const msg::CameraImage& m) {
                                        if (m.encoding() != "jpeg")
                                          return "unsupported image encoding '" + m.encoding() + "'";
                                        if (m.data().empty()) return std::string("empty image");
                                        if (!(m.intrinsics().fx() > 0) || !(m.intrinsics().fy() > 0))
                                          return std::string("bad intrinsics");
                                        return std::string();
                                      },
                                      [this](const msg::CameraImage& m) { return m.drone_id() == drone_id_; }, true});
  for (const Status& st : {image_detections_out_->status(), camera_image_in_->status()}) {
    if (!st) return st;
  }
  return {};
}

void VisualDetectorComponent::on_image(const msg::CameraImage& m) {
  ++images_;
  const cv::Mat bytes(1, static_cast<int>(m.data().size()), CV_8UC1, const_cast<std::uint8_t*>(m.data().data()));
  const cv::Mat image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  if (image.empty() || image.cols != static_cast<int>(m.intrinsics().width()) ||
      image.rows != static_cast<int>(m.intrinsics().height())) {
    if (undecodable_++ == 0) spdlog::warn("dropped an image that does not decode to its stated size");
    return;
  }
  const auto blobs = find_blobs(image, settings_);
  msg::ImageDetections d;
  d.drone_id(drone_id_);
  d.stamp(m.stamp());
  d.intrinsics(m.intrinsics());
  d.pose(m.pose());
  for (const auto& b : blobs) {
    msg::ImageBlob ib;
    ib.u(b.u);
    ib.v(b.v);
    ib.area(b.area);
    ib.hue(b.hue);
    ib.confidence(b.confidence);
    d.blobs().push_back(ib);
  }
  image_detections_out_->write(d);
  // The snapshot keeps the best frame so far: a confident, large detection near the image centre (as a
  // shot that films its target shows it), rewritten at most every 2 s of mission time.
  if (!snapshot_.empty() && !blobs.empty()) {
    const Blob& b = blobs.front();
    const double off =
        std::hypot(b.u - image.cols / 2.0, b.v - image.rows / 2.0) / std::hypot(image.cols / 2.0, image.rows / 2.0);
    const double score = b.confidence * (1.0 - off) * std::min(1.0, b.area / 400.0);
    if (score > 1.1 * snapshot_score_ && m.stamp() - snapshot_time_ >= 2.0 &&
        cv::imwrite(snapshot_, draw_blobs(image, blobs))) {
      snapshot_score_ = score;
      snapshot_time_ = m.stamp();
      spdlog::info("camera frame at t={:.2f} with {} detection(s) (score {:.2f}): {}", m.stamp(), blobs.size(), score,
                   snapshot_);
    }
  }
}

void VisualDetectorComponent::deactivate() {
  spdlog::info("{} images searched, {} skipped (a newer one had come), {} undecodable dropped", images_,
               camera_image_in_->skipped(), undecodable_);
}

}  // namespace cf::vision
