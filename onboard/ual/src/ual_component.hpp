#pragma once
// The vehicle layer component of one drone: takes the shot executor's commands and setpoints, guards them
// with the flight state machine, and drives the backend; publishes the vehicle state on board (every
// autopilot sample) and to the fleet (decimated telemetry for the ground and the neighbours).
//
// Backends (ual.backend): `simulator`, the simulator's autopilot over DDS (autopilot_command, _setpoint,
// _state), or `mavlink`, a PX4 or ArduPilot autopilot over MAVLink 2 (ual.mavlink.url); the latter
// learns the mission origin from its drone's plan (positions go through it) and is also the drone's
// gimbal and camera on board (gimbal and camera commands in, their states out), which the simulator is
// with its own backend.
//
// What it does not do, it says: a command refused (by its flight state machine at once, by the autopilot
// when it answers) goes back to the shot executor on vehicle_refusal; the autopilot lost and back (its
// link, its state, a mode a failsafe or a pilot took) goes to the ground as an alarm (kind autopilot), its
// battery failsafe as one of kind low battery.
#include <memory>
#include <optional>

#include "cf/common/geodesy.hpp"
#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/components/mavlink_port.hpp"
#include "cf/ual/mavlink_payload.hpp"
#include "cf/ual/mavlink_vehicle.hpp"
#include "cf/ual/radio_impairment.hpp"
#include "cf/ual/vehicle.hpp"

namespace cf::ual {

class UalComponent final : public Component, public AutopilotLink {
 public:
  UalComponent(ComponentContext& ctx, std::string drone_id) : ctx_(ctx), drone_id_(std::move(drone_id)) {}
  Status configure() override;
  Status activate() override;
  void deactivate() override;

 private:
  Status configure_simulator_backend(const VehicleSettings& settings);
  Status configure_mavlink_backend(const VehicleSettings& settings);
  void send_command(const AutopilotCommand& command) override;
  void send_velocity(const Vec3& velocity, double yaw_rate) override;
  void on_vehicle_command(const msg::VehicleCommand& c);
  void on_autopilot_state(const msg::DroneState& s);
  void on_mavlink_frame(const mavlink::Frame& f);
  void on_plan(const msg::Plan& p);
  void on_camera_change(const CameraReading& c);
  void publish_state(msg::DroneState s);
  void publish_notices();
  void publish_refusal(const std::string& reason);
  void publish_profile(const VehicleTiming& timing, const std::string& autopilot);
  void send_fleet_state(const msg::DroneState& s);

  ComponentContext& ctx_;
  std::string drone_id_;
  std::unique_ptr<Vehicle> vehicle_;
  std::unique_ptr<RadioImpairment> radio_;
  double fleet_period_ = 0.1;
  double last_fleet_ = -1e9;
  std::uint64_t seq_ = 0;
  msg::VehicleCommand last_command_;  // what an autopilot's later refusal answers
  // The last state published: sent again when the layer's own flight state changes without the
  // autopilot (its state or link lost), so the drone knows at once.
  std::optional<msg::DroneState> last_published_;
  // The MAVLink backend: the vehicle (owned by vehicle_), its link, and the mission frame from the plan.
  MavlinkVehicle* mavlink_ = nullptr;
  std::unique_ptr<mavlink::Link> mavlink_link_;  // until activate() gives it to the port
  std::optional<mavlink::SigningKey> signing_key_;
  std::unique_ptr<MavlinkPayload> payload_;  // its gimbal and camera
  std::string camera_shot_id_;
  std::uint32_t camera_iso_ = 0;
  msg::WhiteBalance camera_white_balance_ = msg::WB_AUTO;
  std::unique_ptr<MavlinkPort> mavlink_port_;
  double mavlink_period_ = 1.0 / 30.0;
  double fence_full_height_ = 120.0;
  std::optional<LocalFrame> frame_;

  // Reads
  std::unique_ptr<Reader<msg::VehicleCommand>> vehicle_command_in_;
  std::unique_ptr<Reader<msg::VelocitySetpoint>> velocity_setpoint_in_;
  std::unique_ptr<Reader<msg::DroneState>> autopilot_state_in_;    // simulator backend
  std::unique_ptr<Reader<msg::Plan>> plan_in_;                     // mavlink backend: the mission origin
  std::unique_ptr<Reader<msg::GimbalCommand>> gimbal_command_in_;  // mavlink backend
  std::unique_ptr<Reader<msg::CameraCommand>> camera_command_in_;  // mavlink backend
  // Writes
  std::unique_ptr<Writer<msg::VehicleCommand>> autopilot_command_out_;     // simulator backend
  std::unique_ptr<Writer<msg::VelocitySetpoint>> autopilot_setpoint_out_;  // simulator backend
  std::unique_ptr<Writer<msg::DroneState>> vehicle_state_out_;
  std::unique_ptr<Writer<msg::DroneState>> fleet_state_out_;
  std::unique_ptr<Writer<msg::VehicleRefusal>> vehicle_refusal_out_;
  std::unique_ptr<Writer<msg::Alarm>> alarm_out_;
  std::unique_ptr<Writer<msg::GimbalState>> gimbal_state_out_;  // mavlink backend
  std::unique_ptr<Writer<msg::CameraState>> camera_state_out_;  // mavlink backend
  std::unique_ptr<Writer<msg::VehicleProfile>> vehicle_profile_out_;
  std::optional<VehicleTiming> simulator_timing_;  // simulator backend: announced at once
  bool profile_sent_ = false;
};

}  // namespace cf::ual
