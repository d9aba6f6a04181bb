#pragma once
// What an autopilot's velocity loop leaves out at speed, learnt in flight and fed forward. A multirotor's
// drag grows with its speed; an autopilot that does not model it makes it up with its velocity loop's
// integral, slowly: PX4 on SIH's drag (1/s) trails its position setpoint by metres at cruise, then
// overshoots and wobbles as the integral unwinds. The companion sees the trail (how far the vehicle is
// behind the target along the way it moves) and learns a gain k (1/s) such that an acceleration
// k * v_ref, sent with the target, keeps the vehicle on it. An autopilot that tracks its target already
// (ArduPilot) leaves k near zero. (The velocity's shortfall would not tell: an autopilot behind its
// position target flies faster than the target's own velocity to catch up.)
//
// Horizontal only (a climb's trail is small and gravity's); learnt only while the target moves at a
// steady speed (a hover tells nothing of drag; while it speeds up or brakes the trail is the autopilot's
// response, which its own loop settles, and learning from it swings the gain round with it), within
// [0, max_gain].
#include "cf/common/geometry.hpp"

namespace cf::ual {

struct DragCompensationSettings {
  bool enabled = true;
  double learning_rate = 0.15;    // 1/(m s^2): gain change per metre of trail per second
  double max_gain = 2.0;          // 1/s
  double min_speed = 1.0;         // m/s of the reference below which nothing is learnt
  double max_acceleration = 0.2;  // m/s^2 of the reference above which nothing is learnt
};

class DragCompensation {
 public:
  explicit DragCompensation(const DragCompensationSettings& s) : s_(s) {}
  // One step over dt seconds of flying a target: where it is, how it moves and speeds up, and where the
  // vehicle is (ENU).
  void learn(const Vec3& target, const Vec3& target_velocity, const Vec3& target_acceleration, const Vec3& position,
             double dt);
  // The acceleration (ENU) to send with a reference moving at `reference_velocity`.
  [[nodiscard]] Vec3 feed_forward(const Vec3& reference_velocity) const;
  [[nodiscard]] double gain() const { return gain_; }

 private:
  DragCompensationSettings s_;
  double gain_ = 0.0;
};

}  // namespace cf::ual
