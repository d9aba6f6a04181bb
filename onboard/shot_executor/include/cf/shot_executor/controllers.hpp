#pragma once
// Drone and gimbal control of the shot executor (paper section IV.B).
#include <optional>

#include "cf/common/shots/shot_geometry.hpp"

namespace cf::executor {

struct TrackingGains {
  double kp = 1.5;         // 1/s, horizontal position error -> velocity
  double kp_z = 1.5;       // 1/s, vertical
  double max_speed = 5.0;  // m/s horizontal
  double max_vertical_speed = 2.5;
  double max_acceleration = 4.0;  // m/s^2 change of the command (smooth setpoints)
  double kp_yaw = 1.5;
  double max_yaw_rate = 1.0;  // rad/s
};

// A shot's reference at one instant, for an autopilot that tracks position, velocity and acceleration.
struct TrajectoryPoint {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
};

struct VelocityCommand {
  Vec3 velocity = Vec3::Zero();
  double yaw_rate = 0.0;
  std::optional<TrajectoryPoint> reference;  // what the velocity tracks, when it is a shot's reference
};

// Saturated proportional control with velocity feed-forward, in 3-D, plus yaw with yaw-rate feed-forward;
// the command's rate of change is limited so setpoints are smooth. The reference goes with the command
// (its acceleration from its velocity's change, smoothed), for an autopilot that tracks it itself.
class DroneTrackingController {
 public:
  explicit DroneTrackingController(const TrackingGains& gains) : g_(gains) {}
  void reset(const Vec3& current_velocity) {
    last_ = current_velocity;
    last_ref_velocity_.reset();
    ref_acceleration_ = Vec3::Zero();
  }
  VelocityCommand update(const Vec3& position, double yaw, const ShotReference& ref, double yaw_rate_ff, double dt);

 private:
  TrackingGains g_;
  Vec3 last_ = Vec3::Zero();
  std::optional<Vec3> last_ref_velocity_;
  Vec3 ref_acceleration_ = Vec3::Zero();
};

struct GimbalGains {
  double kp = 6.0;  // 1/s; with ki: s^2 + 6 s + 9, both poles at -3/s (critically damped)
  double ki = 9.0;  // 1/s^2
  double integral_limit = 0.1;
  double max_rate = 2.5;       // rad/s
  double shaping_step = 0.35;  // rad: how far ahead of the camera a large turn's setpoint runs
};

// Attitude control on SO(3) (Cunha et al.): the error between current and desired camera rotation
// matrices (as angle * axis), with proportional and integral action, gives an angular-rate command in the inertial
// frame, independent of the drone's motion. A large turn follows a level-horizon pan/tilt path (see setpoint). The
// integral freezes while the gimbal is at a joint limit or on such a turn.
class GimbalAttitudeController {
 public:
  explicit GimbalAttitudeController(const GimbalGains& gains) : g_(gains) {}
  void reset() {
    integral_ = Vec3::Zero();
    has_last_ = false;
  }
  // at_limit: the gimbal is pinned at a joint stop. body_yaw: the drone's heading (pans are turned
  // through the front of the body).
  Vec3 update(const Mat3& current, const Mat3& desired, double dt, bool at_limit, double body_yaw);
  [[nodiscard]] const Vec3& integral() const { return integral_; }
  // The attitude the last update's rates steer to (the desired one, or a large turn's step towards it):
  // what a gimbal that takes angles is given.
  [[nodiscard]] const Mat3& target() const { return target_; }

 private:
  Mat3 setpoint(const Mat3& current, const Mat3& desired, double body_yaw);

  GimbalGains g_;
  Vec3 integral_ = Vec3::Zero();
  Mat3 last_desired_ = Mat3::Identity();
  Mat3 target_ = Mat3::Identity();
  bool has_last_ = false;
  bool shaping_ = false;
};

}  // namespace cf::executor
