#pragma once
// The geometry of every canonical shot (paper section III.C, Table II): where the drone should be and
// where the camera should look, given the reference-target frame at shot time tau. Shared by the planner
// (start and end poses), the shot executor (with its trailer frame) and the report (the ideal reference
// from ground truth), so all three mean the same shot.
#include <optional>

#include "cf/common/mission/mission.hpp"
#include "cf/common/shots/rail.hpp"

namespace cf {

// The RT frame: origin at the RT, X along `heading` (rad), Y left, Z up; with its rates.
struct RtFrame {
  Vec3 origin = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double heading = 0.0;
  double heading_rate = 0.0;
};

struct ShotReference {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  // Unit line of sight the camera should have; for ST none it follows the pan/tilt ramps.
  Vec3 camera_direction = Vec3::UnitX();
  double yaw = 0.0;  // drone heading: orbit tangent, trailer heading or bearing to the ST, by shot
};

class ShotGeometry {
 public:
  explicit ShotGeometry(const ShotSpec& shot);

  // Linear ramp of a parameter from _s to _e over the duration.
  [[nodiscard]] double ramp(double start, double end, double tau) const;
  [[nodiscard]] double ramp_rate(double start, double end) const;

  // frame: the RT frame now; start: the RT frame at tau = 0; st_point: where the shooting target is
  // (ST virtual / real); ignored for ST none. Before tau = 0 (a run-up) the ramps hold their _s values
  // and an orbit's azimuth runs on backwards, so the drone arrives at tau = 0 on the shot's own path.
  [[nodiscard]] ShotReference reference(const RtFrame& frame, const RtFrame& start, double tau,
                                        const std::optional<Vec3>& st_point) const;

  [[nodiscard]] const ShotSpec& shot() const { return shot_; }

 private:
  [[nodiscard]] Vec3 position(const RtFrame& frame, const RtFrame& start, double tau) const;
  [[nodiscard]] Vec3 velocity(const RtFrame& frame, double tau) const;
  [[nodiscard]] double drone_yaw(const RtFrame& frame, double tau, const Vec3& camera_direction) const;
  ShotSpec shot_;
};

// The shot's own clock during a flying start (run-up). Over tau in [-T, 0) it runs from standstill to
// full speed: shot_tau' = rate = smoothstep((tau + T) / T), so shot_tau = -T/2 at tau = -T. A drone at
// rest at the run-up pose (shot_tau = -T/2) is under way at the shot's own speed at tau = 0, with no
// jump in the reference's velocity or acceleration. Before the run-up (or without one, T = 0, before
// tau = 0) the clock stands still at its first value.
struct ShotClock {
  double tau = 0.0;   // where the shot's geometry is evaluated
  double rate = 1.0;  // d(shot tau) / d(mission time): the factor on the reference's velocity
};
ShotClock run_up_clock(double tau, double run_up);

// The RT of a virtual-traj shot: the rail travelled at rt.speed from its first point, stopping at the end.
// Before tau = 0 (a run-up) the RT comes along the rail's first direction at the same speed.
class VirtualTrajectory {
 public:
  explicit VirtualTrajectory(const ShotSpec& shot);
  [[nodiscard]] RtFrame frame_at(double tau) const;
  [[nodiscard]] const Rail& rail() const { return rail_; }

 private:
  Rail rail_;
  double speed_;
};

}  // namespace cf
