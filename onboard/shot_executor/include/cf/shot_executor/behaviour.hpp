#pragma once
// Every action the executor runs is a behaviour with activate / run / stop: navigation behaviours use
// the vehicle layer's own calls; shooting behaviours drive the drone and the gimbal together.
#include <map>
#include <optional>
#include <string>

#include "cf/common/mission/plan.hpp"
#include "cf/shot_executor/controllers.hpp"

namespace cf::executor {

struct VehicleRequest {
  enum class Kind { TakeOff, Land, GoTo, Hold };
  Kind kind = Kind::Hold;
  Vec3 target = Vec3::Zero();
  double yaw = 0.0;
  double speed = 0.0;
};

enum class WhiteBalance { Auto, Daylight, Cloudy, Tungsten, Fluorescent };

struct CameraRequest {
  bool recording = false;
  double zoom = 1.0;
  bool autofocus = true;
  std::uint32_t iso = 100;
  WhiteBalance white_balance = WhiteBalance::Auto;
  std::string shot_id;
};

// What one control step asks of the hardware.
struct ExecutorOutputs {
  std::optional<VehicleRequest> vehicle;
  std::optional<VelocityCommand> velocity;
  std::optional<Vec3> gimbal_rate;
  // The camera attitude those rates steer to (for a gimbal that takes angles); with gimbal_rate.
  std::optional<Quat> gimbal_attitude;
  std::optional<CameraRequest> camera;
  std::optional<ExecutorReport> report;
  std::vector<std::string> notes;  // for the operator's log: what changed in how the shot is flown
  // What the action would fly if no other drone were in the way: collision avoidance starts from it.
  std::optional<Vec3> preferred_velocity;
  // What the drone is doing, for the fleet's avoidance (a shooting drone has the way).
  AvoidanceRole role = AvoidanceRole::Idle;
};

// An enforced, fresh conflict warning from this drone's collision avoidance: its velocity comes first.
struct AvoidanceCommand {
  Vec3 velocity = Vec3::Zero();
  std::string other;  // the drone avoided
};

// The latest estimate of an actual target (from this drone's target tracker).
struct TargetTrack {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double stamp = 0.0;  // mission time the estimate is for
  bool stale = false;
};

using TargetTracks = std::map<std::string, TargetTrack>;

// What the visual detector saw in one image, as lines of sight: a pixel and the camera's attitude at
// the exposure (which carries the gravity direction) are all it takes; no 3-D position (paper IV).
struct VisualBlob {
  Vec3 line_of_sight = Vec3::UnitX();  // unit, ENU
  double confidence = 0.0;
  double area = 0.0;  // pixels
};
struct VisualFix {
  double stamp = -1e9;                  // exposure time
  Vec3 camera_position = Vec3::Zero();  // where the camera was then (ENU)
  std::vector<VisualBlob> blobs;        // largest first
};

// The vehicle layer's latest refusal of a command (its own guard's or the autopilot's).
struct VehicleRefusal {
  std::string reason;
  double stamp = -1e9;
};

struct Inputs {
  const VehicleState& vehicle;
  const Mat3& camera;           // camera attitude (to ENU)
  const TargetTracks& targets;  // this drone's estimates of the actual targets
  bool gimbal_at_limit = false;
  bool has_gimbal = false;
  const VisualFix* vision = nullptr;  // the latest image's detections, if a detector runs
  const AvoidanceCommand* avoidance = nullptr;
  const VehicleRefusal* refusal = nullptr;  // the latest, if any
};

enum class Progress { Running, Done, Failed };

struct BehaviourResult {
  Progress progress = Progress::Running;
  std::string reason;
  bool non_finite = false;  // a controller produced NaN/inf: the scheduler treats it as a contingency
};

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  virtual void activate(const Inputs& in, double now, ExecutorOutputs& out) = 0;
  virtual BehaviourResult run(const Inputs& in, double now, double dt, ExecutorOutputs& out) = 0;
  virtual void stop(const Inputs& in, double now, ExecutorOutputs& out) = 0;
  // The mission time the behaviour really started its work (a shot: its first step at tau >= 0).
  [[nodiscard]] virtual double started_at() const = 0;
  // Whether collision avoidance may take over (not during take-off and landing: they are vertical, over
  // a base station planned apart from the others).
  [[nodiscard]] virtual bool avoidable() const { return true; }
  // What the drone flying this does, as the others' avoidance weighs it.
  [[nodiscard]] virtual AvoidanceRole role() const { return AvoidanceRole::Transit; }
  // Avoidance has let go: take the vehicle back (a go-to sends its waypoint again).
  virtual void resume(const Inputs& /*in*/, ExecutorOutputs& /*out*/) {}
};

}  // namespace cf::executor
