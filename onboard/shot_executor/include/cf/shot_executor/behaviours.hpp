#pragma once
#include <memory>

#include "cf/common/shots/trailer_reference.hpp"
#include "cf/shot_executor/behaviour.hpp"
#include "cf/shot_executor/rt_smoother.hpp"

namespace cf::executor {

struct ExecutorSettings {
  TrackingGains tracking;
  GimbalGains gimbal;
  double rt_smoothing_bandwidth = 2.5;  // rad/s, smoother of a target-following RT's position
  double arrival_radius = 0.6;          // go-to waypoint reached
  // An intermediate go-to waypoint (a corner round a no-fly zone) is passed this close, without stopping,
  // when the path turns there by less than corner_max_turn_deg; a sharper turn stops there first.
  double corner_radius = 2.0;
  double corner_max_turn_deg = 100.0;
  double arrival_speed = 0.6;
  double takeoff_tolerance = 0.5;
  double navigation_timeout_margin = 30.0;  // s beyond the expected travel time
  int takeoff_refusals = 3;                 // a take-off refused this many times fails (with the last reason)
  // s a take-off may wait on the ground for the vehicle to arm (an autopilot just switched on gets its
  // position estimate first); the climb's own time counts from when it left the ground.
  double takeoff_arming_timeout = 150.0;
  std::uint32_t iso = 100;
  WhiteBalance white_balance = WhiteBalance::Auto;  // the day's light, set per host (auto: the camera's)
  double vision_timeout = 1.0;                      // s: a detection older than this no longer points the camera
  double vision_gate = deg2rad(8.0);                // a blob this far from the GPS estimate's direction is not the ST
  double vision_min_confidence = 0.5;
  bool vision_enabled = true;     // false: GPS points the camera even when the target is seen (to compare)
  double target_hold_time = 3.0;  // s a shot keeps the last good estimate of a lost target
  // s: before a scheduled shot on a target, its start pose is predicted at most this far ahead (beyond the
  // run-up's half): the wait follows the target until then.
  double target_lookahead = 4.0;
};

// Take-off to the action's waypoint altitude, via the vehicle layer.
class TakeOffBehaviour final : public Behaviour {
 public:
  TakeOffBehaviour(const PlannedAction& action, const ExecutorSettings& s) : action_(action), s_(s) {}
  void activate(const Inputs& in, double now, ExecutorOutputs& out) override;
  BehaviourResult run(const Inputs& in, double now, double dt, ExecutorOutputs& out) override;
  void stop(const Inputs&, double, ExecutorOutputs&) override {}
  [[nodiscard]] double started_at() const override { return started_; }
  [[nodiscard]] bool avoidable() const override { return false; }

 private:
  PlannedAction action_;
  ExecutorSettings s_;
  double target_z_ = 0.0;
  double started_ = -1.0;
  double last_request_ = -1.0;
  std::optional<double> armed_at_;  // when the vehicle left landed-disarmed
  int refusals_ = 0;
  double last_refusal_ = -1e9;  // stamp of the latest refusal counted
};

// Go-to through the action's waypoints in order, via the vehicle layer's go-to.
class GoToBehaviour final : public Behaviour {
 public:
  GoToBehaviour(const PlannedAction& action, const ExecutorSettings& s) : action_(action), s_(s) {}
  void activate(const Inputs& in, double now, ExecutorOutputs& out) override;
  BehaviourResult run(const Inputs& in, double now, double dt, ExecutorOutputs& out) override;
  void stop(const Inputs&, double, ExecutorOutputs&) override {}
  [[nodiscard]] double started_at() const override { return started_; }
  void resume(const Inputs& in, ExecutorOutputs& out) override { send(next_, in, out); }

 private:
  void send(std::size_t i, const Inputs& in, ExecutorOutputs& out) const;
  PlannedAction action_;
  ExecutorSettings s_;
  GimbalAttitudeController gimbal_{s_.gimbal};
  std::vector<bool> pass_through_;  // per waypoint: a gentle corner, flown through
  std::size_t next_ = 0;
  double started_ = -1.0;
  double deadline_ = 0.0;
};

class LandBehaviour final : public Behaviour {
 public:
  explicit LandBehaviour(const ExecutorSettings& s) : s_(s) {}
  void activate(const Inputs& in, double now, ExecutorOutputs& out) override;
  BehaviourResult run(const Inputs& in, double now, double dt, ExecutorOutputs& out) override;
  void stop(const Inputs&, double, ExecutorOutputs&) override {}
  [[nodiscard]] double started_at() const override { return started_; }
  [[nodiscard]] bool avoidable() const override { return false; }

 private:
  ExecutorSettings s_;
  double started_ = -1.0;
};

// Whether vision or GPS points the camera during a shot with a real ST: a note when that changes
// (vision lost the target, saw it again) and, at the end, the share of the shot vision pointed.
class PointingSourceLog {
 public:
  void step(bool by_vision, double now, const std::string& shot, const std::string& target, const std::string& why_not,
            ExecutorOutputs& out);
  void finish(const std::string& shot, ExecutorOutputs& out) const;

 private:
  std::optional<bool> by_vision_;
  long vision_steps_ = 0;
  long steps_ = 0;
};

// A shot: before its start time it holds the start pose (or, with a run-up, the run-up pose) with the
// camera on its first framing; a run-up flies the shot's path from run_up seconds before start_time on
// the shot clock (run_up_clock); from start_time for `duration` it flies the trailer reference and
// points the gimbal; then it holds the end.
class ShootingBehaviour final : public Behaviour {
 public:
  ShootingBehaviour(const PlannedAction& action, std::optional<double> start_time, const ExecutorSettings& s);
  void activate(const Inputs& in, double now, ExecutorOutputs& out) override;
  BehaviourResult run(const Inputs& in, double now, double dt, ExecutorOutputs& out) override;
  void stop(const Inputs& in, double now, ExecutorOutputs& out) override;
  [[nodiscard]] double started_at() const override { return started_; }
  // Sets (or moves) the start time while holding the start pose.
  void schedule(double start_time) { start_time_ = start_time; }
  // Waiting at its start (or run-up) pose, then shooting from the run-up on.
  [[nodiscard]] AvoidanceRole role() const override { return role_; }

 private:
  // The RT now: the rail at the planned speed, the target's projection on the rail, or the target.
  [[nodiscard]] std::optional<RtFrame> raw_rt(double tau, double now, double dt, bool holding, const Inputs& in);
  // While holding, the start frame follows an RT from a target (a real target may still move).
  void hold_at(const RtFrame& rt);
  // An RT from a target `seconds` on at its present velocity (along its rail, for a virtual path).
  [[nodiscard]] RtFrame ahead_of_time(const RtFrame& rt, double seconds) const;
  [[nodiscard]] std::optional<TargetTrack> target(const std::string& id, double now, const Inputs& in);
  [[nodiscard]] std::optional<Vec3> shooting_target(const RtFrame& frame, double now, const Inputs& in);
  // A real ST sensed by the camera: the line of sight to its blob in the latest image, if fresh.
  [[nodiscard]] std::optional<Vec3> visual_line_of_sight(const std::optional<Vec3>& gps_point, double now,
                                                         const Inputs& in);
  ShotSpec shot_;
  std::string action_id_;
  std::optional<double> start_time_;
  double run_up_;
  ExecutorSettings s_;
  ShotGeometry geometry_;
  VirtualTrajectory rt_;                          // a virtual-traj RT; its rail is a virtual-path RT's too
  std::map<std::string, TargetTrack> last_good_;  // per target: the last estimate that was not stale
  std::string target_problem_;                    // why the last target() call found nothing
  std::string vision_problem_;                    // why the last image did not point the camera
  TrailerReference trailer_;
  RtSmoother smoother_;
  DroneTrackingController drone_;
  GimbalAttitudeController gimbal_;
  RtFrame start_frame_;
  PointingSourceLog pointing_log_;
  double started_ = -1.0;
  double last_yaw_ref_ = 0.0;
  bool has_last_yaw_ = false;
  bool recording_ = false;
  AvoidanceRole role_ = AvoidanceRole::Waiting;
};

std::unique_ptr<Behaviour> make_behaviour(const ExecutorOrder& order, const ExecutorSettings& s);

}  // namespace cf::executor
