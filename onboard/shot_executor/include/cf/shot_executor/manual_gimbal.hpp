#pragma once
// The director's hand on the gimbal and the lens (the dashboard's gimbal_override samples). While held,
// the director's pan and tilt rates replace the shot's gimbal rates and the director's zoom and focus
// replace the shot's; the shot's own requests go on being remembered, so that on release (or when the
// samples stop coming: a page or a link gone) the lens is put back as the shot wants it and the shot's
// pointing takes the gimbal again from wherever the director left it.
#include <optional>
#include <string>

#include "cf/common/geometry.hpp"
#include "cf/shot_executor/behaviour.hpp"

namespace cf::executor {

struct GimbalHand {
  bool taken = false;
  double pan_rate = 0.0;   // rad/s about the vertical, positive counter-clockwise
  double tilt_rate = 0.0;  // rad/s about the camera's left axis, positive down
  double zoom = 1.0;
  bool autofocus = true;
  std::string who;
};

class ManualGimbal {
 public:
  explicit ManualGimbal(double timeout) : timeout_(timeout) {}
  // A sample from the director, received at mission time `now`.
  void on_hand(const GimbalHand& hand, double now);
  // The step's outputs as the hardware gets them: the director's where held. `camera` is the camera's
  // attitude (camera frame to ENU), for the axis the tilt turns about. Notes the hand's changes.
  void apply(const Mat3& camera, double now, ExecutorOutputs& out);
  [[nodiscard]] bool held() const { return held_.has_value(); }

 private:
  void release(const std::string& why, ExecutorOutputs& out);

  double timeout_;
  std::optional<GimbalHand> held_;
  double last_heard_ = -1e9;
  bool lens_changed_ = false;               // a sample moved the zoom or the focus since the last step
  std::optional<CameraRequest> shot_lens_;  // the shot's latest camera request
  // Where the director's rates have turned the camera to, for a gimbal that takes angles.
  std::optional<Mat3> hand_target_;
  double last_apply_ = 0.0;
};

}  // namespace cf::executor
