#pragma once
// The geometry of every canonical shot (paper section III.C, Table II): where the drone should be and
// where the camera should look, given the reference-target frame at shot time tau. Shared by the planner
// (start and end poses), the shot executor (with its trailer frame) and the report (the ideal reference
// from ground truth), so all three mean the same shot.
#include <optional>

#include "cf/common/mission/mission.hpp"
#include "cf/common/shots/rail.hpp"

namespace cf {

// The RT frame: origin at the RT, X along `heading` (rad), Y left, Z up; with its rates. An RT on a
// rail also says where on it it is: arc length `s` (negative before its start, on a run-up) and rate.
struct RtFrame {
  Vec3 origin = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double heading = 0.0;
  double heading_rate = 0.0;
  double s = 0.0;
  double s_rate = 0.0;
};

struct ShotReference {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  // Unit line of sight the camera should have; for ST none it follows the pan/tilt ramps.
  Vec3 camera_direction = Vec3::UnitX();
  double yaw = 0.0;  // drone heading: orbit tangent, trailer heading or bearing to the ST, by shot
};

// Where an RT runs on a rail (virtual-traj, virtual-path), a formation offset (chase, lead, flyby,
// lateral, establish) is taken along the rail, not along a straight X axis: x metres ahead is the rail's
// point x metres further on, y metres left is beside it there. So round a bend a lead flies the road
// ahead of the RT and a lateral the curve parallel to it: each follows the rail's own turn, in one
// direction, never backwards (the rail's corner radius is at least twice y). Off the rail's ends the
// rail runs on straight. An actual-target RT has no rail: its offsets turn with the trailer's bar.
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
  [[nodiscard]] Vec3 offset(double tau) const;       // (x, y, z) in the RT frame
  [[nodiscard]] Vec3 offset_rate(double tau) const;  // its ramps' rates
  ShotSpec shot_;
  std::optional<Rail> rail_;  // the rail offsets are taken along, for an RT on one
};

// The bar of a shot's trailer (TrailerReference), part of the shot's geometry (the executor flies it,
// the report measures against it, the planner predicts with it): at least 5 m, and at least the shot's
// largest offset from its RT when the RT is a target (half of it on a rail), so that the bar's turn at a
// bend swings the drone at the end of its lever no harder than it can fly.
double trailer_length(const ShotSpec& shot);

// How round a shot's rail turns at its corners (Rail::rounded): twice its sideways offset, so a drone
// beside the RT on the inside of a bend still flies forward (at half the RT's speed at worst, 1.5 times
// it outside), and 1.5 bars, so the bar keeps up with the turn (its angle to the rail stays under 42
// degrees). A lead or a chase then sweeps sideways at most 4/3 of the RT's speed; the planner checks
// the speeds this needs against the drone's.
double rail_corner_radius(const ShotSpec& shot);
// The shot's rail with its corners rounded: what a virtual-traj RT travels and a virtual-path RT's
// target is projected on.
Rail shot_rail(const ShotSpec& shot);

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
// Before its first point (a run-up) the RT comes along the rail's first direction at the same speed.
// The planner also moves a target's expected RT this way: along its route, from where it is expected.
class VirtualTrajectory {
 public:
  explicit VirtualTrajectory(const ShotSpec& shot);
  // `start`: arc length of the RT at tau = 0.
  VirtualTrajectory(Rail rail, double speed, double start = 0.0);
  [[nodiscard]] RtFrame frame_at(double tau) const;
  [[nodiscard]] const Rail& rail() const { return rail_; }

 private:
  Rail rail_;
  double speed_;
  double start_ = 0.0;
};

// A virtual-path RT: the point of the rail nearest the target, moving with the target's speed along it.
RtFrame projected_on_rail(const Rail& rail, const Vec3& target_position, const Vec3& target_velocity);

}  // namespace cf
