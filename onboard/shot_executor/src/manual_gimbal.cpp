#include "cf/shot_executor/manual_gimbal.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace cf::executor {

namespace {
// rad the director's angle may run ahead of the camera before it starts again from it.
constexpr double kHandLead = 0.3;
}  // namespace

void ManualGimbal::on_hand(const GimbalHand& hand, double now) {
  last_heard_ = now;
  if (!hand.taken) {
    if (held_) held_->taken = false;  // released at the next step, with its note
    return;
  }
  const bool taking = !held_ || !held_->taken;
  if (taking || held_->zoom != hand.zoom || held_->autofocus != hand.autofocus) lens_changed_ = true;
  held_ = hand;
}

void ManualGimbal::apply(const Mat3& camera, double now, ExecutorOutputs& out) {
  if (out.camera) shot_lens_ = out.camera;
  if (!held_) return;
  if (!held_->taken) {
    release("handed back by " + held_->who, out);
    return;
  }
  if (now - last_heard_ > timeout_) {
    release(fmt::format("no word from {} for {:.1f} s", held_->who, now - last_heard_), out);
    return;
  }
  if (lens_changed_) {
    out.notes.push_back(fmt::format("gimbal and lens by hand ({}): zoom {:.2f}, {}", held_->who, held_->zoom,
                                    held_->autofocus ? "autofocus" : "manual focus"));
  }
  // Pan about the world's vertical (a level sweep wherever the camera looks); tilt about the camera's own
  // left axis (rotating the optical axis x about y by a positive angle lowers it).
  const Vec3 rate = Vec3(0.0, 0.0, held_->pan_rate) + held_->tilt_rate * Vec3(camera.col(1));
  out.gimbal_rate = rate;
  // The angle the rates have turned to since the hand took it; a gimbal held back (at a stop) does not
  // let it run away: it starts again from the camera.
  const double dt = hand_target_ ? std::clamp(now - last_apply_, 0.0, 0.2) : 0.0;
  if (!hand_target_ || Eigen::AngleAxisd(Mat3(*hand_target_ * camera.transpose())).angle() > kHandLead)
    hand_target_ = camera;
  if (rate.norm() > 1e-12) hand_target_ = Mat3(Eigen::AngleAxisd(rate.norm() * dt, rate.normalized()) * *hand_target_);
  last_apply_ = now;
  out.gimbal_attitude = Quat(*hand_target_);
  if (out.camera || lens_changed_) {
    CameraRequest lens = shot_lens_.value_or(CameraRequest{});
    lens.zoom = held_->zoom;
    lens.autofocus = held_->autofocus;
    out.camera = lens;
  }
  lens_changed_ = false;
}

void ManualGimbal::release(const std::string& why, ExecutorOutputs& out) {
  out.notes.push_back("gimbal and lens " + why + ": the shot points the camera again");
  held_.reset();
  hand_target_.reset();
  lens_changed_ = false;
  // The lens as the shot last asked for it (the gimbal follows from the shot's next rates, already in out).
  if (!out.camera && shot_lens_) out.camera = shot_lens_;
}

}  // namespace cf::executor
