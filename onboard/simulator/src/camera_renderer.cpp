#include "cf/simulator/camera_renderer.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace cf::sim {
namespace {

const cv::Scalar kSky(235, 206, 160);
// Dull (unsaturated) ground and sky: a target is the only strongly saturated colour in view.
const cv::Scalar kGround(70, 115, 85);
const cv::Scalar kGrid(95, 140, 110);
constexpr double kNear = 0.2;  // m in front of the camera: closer points are clipped

// A ground segment's end points in the camera frame, clipped against the near plane.
std::optional<std::pair<Vec3, Vec3>> clip(const Vec3& a, const Vec3& b) {
  if (a.x() < kNear && b.x() < kNear) return std::nullopt;
  if (a.x() >= kNear && b.x() >= kNear) return std::make_pair(a, b);
  const double u = (kNear - a.x()) / (b.x() - a.x());
  const Vec3 c = a + u * (b - a);
  return a.x() < kNear ? std::make_pair(c, b) : std::make_pair(a, c);
}

cv::Point2d pixel_of(const CameraIntrinsics& k, const Vec3& c) {
  return {k.cx - k.fx * c.y() / c.x(), k.cy - k.fy * c.z() / c.x()};
}

}  // namespace

cv::Scalar target_colour(std::size_t index) {
  static const std::array<cv::Scalar, 4> palette{cv::Scalar(0, 110, 255), cv::Scalar(255, 0, 200),
                                                 cv::Scalar(0, 230, 255), cv::Scalar(40, 40, 230)};
  return palette[index % palette.size()];
}

cv::Mat render_view(const CameraIntrinsics& k, const Mat3& camera, const Vec3& position,
                    const std::vector<TargetAppearance>& targets) {
  cv::Mat img(k.height, k.width, CV_8UC3, kSky);
  const Mat3 to_cam = camera.transpose();
  // Ground: the part of the image whose rays go down. Filled per column span between the horizon and
  // the bottom, from the direction of the world's "down" in the camera frame (exact for a plane).
  const Vec3 up = to_cam * Vec3::UnitZ();
  for (int v = 0; v < k.height; ++v) {
    // A pixel's ray c = (1, (cx-u)/fx, (cy-v)/fy) goes down when up . c < 0: linear in u for a row.
    const double a = -up.y() / k.fx;                                              // coefficient of u
    const double b = up.x() + up.y() * k.cx / k.fx + up.z() * (k.cy - v) / k.fy;  // constant part
    // up . c = a u + b < 0
    int lo = 0, hi = k.width;
    if (std::abs(a) < 1e-12) {
      if (b >= 0) continue;
    } else {
      const double u0 = -b / a;
      if (a > 0)
        hi = static_cast<int>(std::clamp(std::floor(u0), 0.0, static_cast<double>(k.width)));
      else
        lo = static_cast<int>(std::clamp(std::ceil(u0), 0.0, static_cast<double>(k.width)));
    }
    if (hi > lo) img.row(v).colRange(lo, hi).setTo(kGround);
  }
  // A 5 m grid on the ground around the point below the camera.
  const double span = 150.0, step = 5.0;
  const double gx = std::round(position.x() / step) * step, gy = std::round(position.y() / step) * step;
  for (double d = -span; d <= span; d += step) {
    for (const auto& [a, b] : {std::make_pair(Vec3(gx + d, gy - span, 0), Vec3(gx + d, gy + span, 0)),
                               std::make_pair(Vec3(gx - span, gy + d, 0), Vec3(gx + span, gy + d, 0))}) {
      if (const auto seg = clip(to_cam * (a - position), to_cam * (b - position))) {
        cv::line(img, pixel_of(k, seg->first), pixel_of(k, seg->second), kGrid, 1, cv::LINE_AA);
      }
    }
  }
  // Targets, far ones first: a disc facing the camera, radius in pixels from its distance.
  std::vector<const TargetAppearance*> order;
  order.reserve(targets.size());
  for (const auto& t : targets) order.push_back(&t);
  std::sort(order.begin(), order.end(), [&](const auto* a, const auto* b) {
    return (a->position - position).squaredNorm() > (b->position - position).squaredNorm();
  });
  for (const auto* t : order) {
    const Vec3 c = to_cam * (t->position - position);
    if (c.x() < kNear) continue;
    const int r = std::max(1, static_cast<int>(std::lround(k.fx * t->radius / c.x())));
    cv::circle(img, pixel_of(k, c), r, t->colour, cv::FILLED, cv::LINE_AA);
  }
  return img;
}

}  // namespace cf::sim
