#pragma once
// The one table of topics: name, IDL type and QoS profile of every topic in the system. Topic names and
// QoS profile names are spelled here and nowhere else (the profiles themselves live in deploy/qos/*.xml).
#include <string>
#include <string_view>
#include <vector>

#include "cinefleet/msg/conflict.h"
#include "cinefleet/msg/drone_state.h"
#include "cinefleet/msg/event.h"
#include "cinefleet/msg/payload.h"
#include "cinefleet/msg/plan.h"
#include "cinefleet/msg/status.h"
#include "cinefleet/msg/target.h"
#include "cinefleet/msg/truth.h"
#include "cinefleet/msg/vehicle.h"
#include "cinefleet/msg/vision.h"

namespace cf {

namespace msg = cinefleet::msg;

// Fleet topics are the ground's (and the director's tools'), in the default partition. Everything a drone
// writes lives in that drone's partition: its on-board topics match only endpoints of the same drone (its
// 50 Hz streams never reach another drone or the ground, wherever discovery finds them), and what it
// tells the others (cinefleet/* topics of this scope) is read from every drone's partition. The partition
// is what DDS Security's permissions grant (only drone N writes in drone N's), and a reader drops a
// sample naming another drone than its writer's partition (a drone speaking for another).
enum class TopicScope { Fleet, Vehicle };

inline std::string vehicle_partition(std::string_view drone) {
  return "cinefleet.vehicle." + std::string(drone);
}
inline constexpr std::string_view kAnyVehiclePartition = "cinefleet.vehicle.*";

// The topics that cross the radio link between a drone and the ground are the cinefleet/* ones; onboard/*
// and sim/* stay on the host that writes them.
inline bool crosses_link(std::string_view topic) {
  return topic.substr(0, 10) == "cinefleet/";
}

template <typename Msg>
struct TopicBinding;

template <typename Msg>
struct TopicSpec {
  using MsgType = Msg;
  std::string_view name;
  std::string_view qos_profile;
  std::string_view description;
  TopicScope scope = TopicScope::Fleet;

  // The topic on board one drone, on several (a simulator serving them), or on any (an observer).
  [[nodiscard]] TopicBinding<Msg> on(std::string_view drone) const { return {*this, {vehicle_partition(drone)}}; }
  [[nodiscard]] TopicBinding<Msg> on(const std::vector<std::string>& drones) const {
    TopicBinding<Msg> b{*this, {}};
    for (const auto& d : drones) b.partitions.push_back(vehicle_partition(d));
    return b;
  }
  [[nodiscard]] TopicBinding<Msg> on_any_vehicle() const { return {*this, {std::string(kAnyVehiclePartition)}}; }
};

// A topic and the partitions an endpoint joins (none: the default partition of the fleet topics).
template <typename Msg>
struct TopicBinding {
  TopicSpec<Msg> spec;
  std::vector<std::string> partitions;
  TopicBinding(const TopicSpec<Msg>& s) : spec(s) {}  // NOLINT(google-explicit-constructor): fleet topics
  TopicBinding(const TopicSpec<Msg>& s, std::vector<std::string> p) : spec(s), partitions(std::move(p)) {}
  // Why this binding cannot make an endpoint (an on-board topic needs its drone), or empty.
  [[nodiscard]] std::string misuse() const {
    if (spec.scope == TopicScope::Vehicle && partitions.empty())
      return std::string(spec.name) + " is on board one drone: its endpoint must name the drone (topic.on(id))";
    if (spec.scope == TopicScope::Fleet && !partitions.empty())
      return std::string(spec.name) + " is a fleet topic: it has no drone partition";
    return {};
  }
};

namespace qos {
inline constexpr std::string_view kMissionState = "mission_state";
inline constexpr std::string_view kCommand = "command";
inline constexpr std::string_view kOrder = "order";  // the director's: kept for readers that match late
inline constexpr std::string_view kTelemetry = "telemetry";
inline constexpr std::string_view kOnboardStream = "onboard_stream";
inline constexpr std::string_view kImageStream = "image_stream";
inline constexpr std::string_view kTruth = "truth";  // every sample, the last seconds' to a late reader
}  // namespace qos

namespace topics {
// Across the radio link: the ground's (fleet scope) and the drones' (vehicle scope: in each one's partition).
inline constexpr TopicSpec<msg::Plan> plan{"cinefleet/plan", qos::kMissionState, "per-drone action list"};
inline constexpr TopicSpec<msg::Event> event{"cinefleet/event", qos::kMissionState, "mission events with their time"};
inline constexpr TopicSpec<msg::EventRequest> event_request{"cinefleet/event_request", qos::kCommand,
                                                            "ask the ground to raise an event"};
inline constexpr TopicSpec<msg::MissionEdit> mission_edit{"cinefleet/mission_edit", qos::kOrder,
                                                          "the director's re-planning: a drone or a shot taken out"};
inline constexpr TopicSpec<msg::DroneState> fleet_state{"cinefleet/fleet_state", qos::kTelemetry,
                                                        "drone telemetry, 10 Hz", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::ActionStatus> action_status{"cinefleet/action_status", qos::kMissionState,
                                                            "state of each planned action", TopicScope::Vehicle};
// The same type as plan: what a scheduler flies, numbered as it runs the actions (a plan sent while it
// flies follows the running action). A ground station that restarts takes the mission up from these.
inline constexpr TopicSpec<msg::Plan> flown_plan{"cinefleet/flown_plan", qos::kMissionState,
                                                 "the action list each scheduler is flying", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::SchedulerStatus> scheduler_status{
    "cinefleet/scheduler_status", qos::kMissionState, "state of each drone's scheduler", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::MissionStatus> mission_status{"cinefleet/mission_status", qos::kMissionState,
                                                              "state of the mission"};
inline constexpr TopicSpec<msg::MissionLog> mission_log{"cinefleet/mission_log", qos::kMissionState,
                                                        "the mission controller's log (JSON), the report's input"};
inline constexpr TopicSpec<msg::Alarm> alarm{"cinefleet/alarm", qos::kCommand, "a drone's contingencies",
                                             TopicScope::Vehicle};
inline constexpr TopicSpec<msg::Alarm> ground_alarm{"cinefleet/ground_alarm", qos::kOrder,
                                                    "the director's orders to land (source ground)"};
inline constexpr TopicSpec<msg::TargetMeasurement> target_measurement{"cinefleet/target_measurement", qos::kTelemetry,
                                                                      "GPS fixes from target devices"};
inline constexpr TopicSpec<msg::TargetEstimate> target_estimate{"cinefleet/target_estimate", qos::kTelemetry,
                                                                "filtered target estimates", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::ConflictWarning> conflict_warning{"cinefleet/conflict_warning", qos::kTelemetry,
                                                                  "collision-avoidance warnings", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::GimbalOverride> gimbal_override{
    "cinefleet/gimbal_override", qos::kCommand, "the director's hand on a drone's gimbal and lens, while held"};
inline constexpr TopicSpec<msg::CameraState> camera_state{"cinefleet/camera_state", qos::kMissionState,
                                                          "camera settings and recording", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::VehicleProfile> vehicle_profile{"cinefleet/vehicle_profile", qos::kMissionState,
                                                                "how long the vehicle takes off, lands, speeds up",
                                                                TopicScope::Vehicle};
// On board one drone.
inline constexpr TopicSpec<msg::DroneState> vehicle_state{"onboard/vehicle_state", qos::kOnboardStream,
                                                          "vehicle state, 50 Hz", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::VehicleCommand> vehicle_command{"onboard/vehicle_command", qos::kCommand,
                                                                "take-off, land, go-to, hold", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::VehicleRefusal> vehicle_refusal{
    "onboard/vehicle_refusal", qos::kCommand, "the vehicle layer's or the autopilot's refusals, with the reason",
    TopicScope::Vehicle};
inline constexpr TopicSpec<msg::VelocitySetpoint> velocity_setpoint{"onboard/velocity_setpoint", qos::kOnboardStream,
                                                                    "velocity setpoints", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::VelocitySetpoint> preferred_velocity{
    "onboard/preferred_velocity", qos::kOnboardStream, "what the running action would fly without avoidance",
    TopicScope::Vehicle};
// The current order and its progress are state, not one-shot commands: an executor that matches late
// (or restarts) must still get the order the scheduler sent before it was discovered.
inline constexpr TopicSpec<msg::ExecutorCommand> executor_command{"onboard/executor_command", qos::kMissionState,
                                                                  "scheduler -> shot executor: the current order",
                                                                  TopicScope::Vehicle};
inline constexpr TopicSpec<msg::ExecutorStatus> executor_status{
    "onboard/executor_status", qos::kMissionState, "shot executor -> scheduler: its progress", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::GimbalCommand> gimbal_command{"onboard/gimbal_command", qos::kOnboardStream,
                                                              "inertial angular rates", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::GimbalState> gimbal_state{"onboard/gimbal_state", qos::kOnboardStream,
                                                          "camera attitude and joints", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::CameraImage> camera_image{"onboard/camera_image", qos::kImageStream,
                                                          "camera images (JPEG), 10 Hz", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::ImageDetections> image_detections{
    "onboard/image_detections", qos::kOnboardStream, "target-like blobs in each image", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::CameraCommand> camera_command{"onboard/camera_command", qos::kMissionState,
                                                              "camera settings", TopicScope::Vehicle};
// Vehicle layer <-> autopilot (the simulator's, in simulation).
inline constexpr TopicSpec<msg::VehicleCommand> autopilot_command{"sim/autopilot_command", qos::kCommand,
                                                                  "autopilot modes", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::VelocitySetpoint> autopilot_setpoint{
    "sim/autopilot_setpoint", qos::kOnboardStream, "autopilot velocity setpoints", TopicScope::Vehicle};
inline constexpr TopicSpec<msg::DroneState> autopilot_state{"sim/autopilot_state", qos::kOnboardStream,
                                                            "autopilot state", TopicScope::Vehicle};
// The simulator's ground truth (simulation only), for recordings to rebuild the report from.
inline constexpr TopicSpec<msg::DroneTruth> drone_truth{"sim/drone_truth", qos::kTruth, "simulated drone's true state",
                                                        TopicScope::Vehicle};
inline constexpr TopicSpec<msg::TargetTruth> target_truth{"sim/target_truth", qos::kTruth,
                                                          "simulated target's true state"};

// Calls f(spec) for every topic of the table (the CLI's `topics` and `echo` use this).
template <typename F>
void for_each_topic(F&& f) {
  f(plan), f(flown_plan), f(event), f(event_request), f(mission_edit), f(fleet_state), f(action_status),
      f(scheduler_status);
  f(mission_status), f(mission_log);
  f(alarm), f(ground_alarm), f(target_measurement), f(target_estimate), f(conflict_warning), f(gimbal_override),
      f(camera_state), f(vehicle_profile);
  f(vehicle_state), f(vehicle_command), f(vehicle_refusal), f(velocity_setpoint), f(preferred_velocity),
      f(executor_command), f(executor_status);
  f(gimbal_command), f(gimbal_state), f(camera_image), f(image_detections), f(camera_command);
  f(autopilot_command), f(autopilot_setpoint), f(autopilot_state), f(drone_truth), f(target_truth);
}
}  // namespace topics

}  // namespace cf
