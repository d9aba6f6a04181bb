#pragma once
// The simulator component: steps the SimWorld on the mission clock and talks to the rest of the system
// exactly as the hardware would — autopilot commands and state, gimbal and camera, target GPS devices.
#include <map>
#include <memory>
#include <string>

#include "cf/common/geodesy.hpp"
#include "cf/common/mission/mission.hpp"
#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/components/mavlink_port.hpp"
#include "cf/simulator/mavlink_vehicle_server.hpp"
#include "cf/simulator/truth_recorder.hpp"
#include "cf/simulator/world.hpp"

namespace cf::sim {

// What one simulated vehicle says on board its drone (each in that drone's partition, so a drone's
// processes hear only their own vehicle).
struct VehicleOutputs {
  std::unique_ptr<Writer<msg::DroneState>> autopilot_state_out;  // none where MAVLink serves the autopilot
  std::unique_ptr<Writer<msg::GimbalState>> gimbal_state_out;
  std::unique_ptr<Writer<msg::CameraImage>> camera_image_out;  // rendered only while someone reads
  std::unique_ptr<Writer<msg::CameraState>> camera_state_out;
  std::unique_ptr<Writer<msg::DroneTruth>> drone_truth_out;  // simulation only: what really happened
};

// A simulated drone's autopilot served over MAVLink (simulator.mavlink): its server and its UDP port.
struct MavlinkVehicle {
  std::unique_ptr<MavlinkVehicleServer> server;
  std::unique_ptr<mavlink::Link> link;  // until activate() gives it to the port
  std::unique_ptr<MavlinkPort> port;
};

class SimulatorComponent final : public Component {
 public:
  SimulatorComponent(ComponentContext& ctx, Mission mission, std::string truth_dir);
  Status configure() override;
  Status activate() override;
  void deactivate() override;

 private:
  void advance_physics();
  void deliver_fixes();
  void publish_state();
  void publish_images();
  void record_truth();
  void on_autopilot_command(const msg::VehicleCommand& c);
  void on_camera_command(const msg::CameraCommand& c);
  Status make_endpoints();
  Status make_mavlink_vehicles();

  ComponentContext& ctx_;
  Mission mission_;
  LocalFrame frame_;
  std::string truth_dir_;
  std::unique_ptr<SimWorld> world_;
  std::unique_ptr<TruthRecorder> truth_;
  double physics_dt_ = 0.01;
  double state_period_ = 0.02;
  double truth_period_ = 0.02;
  double image_period_ = 0.1;
  int jpeg_quality_ = 85;
  double last_step_ = 0.0;
  std::uint64_t fix_seq_ = 0;
  bool target_devices_ = true;
  std::map<std::string, MavlinkVehicle> mavlink_;  // by drone id, when simulator.mavlink.enabled
  std::optional<mavlink::SigningKey> mavlink_key_;

  // Reads (the on-board ones from every served vehicle's partition)
  std::unique_ptr<Reader<msg::VehicleCommand>> autopilot_command_in_;
  std::unique_ptr<Reader<msg::VelocitySetpoint>> autopilot_setpoint_in_;
  std::unique_ptr<Reader<msg::GimbalCommand>> gimbal_command_in_;
  std::unique_ptr<Reader<msg::CameraCommand>> camera_command_in_;
  std::unique_ptr<Reader<msg::Event>> event_in_;
  // Writes
  std::map<std::string, VehicleOutputs> vehicle_out_;                       // by drone id
  std::unique_ptr<Writer<msg::TargetMeasurement>> target_measurement_out_;  // when it is the target devices
  std::unique_ptr<Writer<msg::TargetTruth>> target_truth_out_;              // the same
};

}  // namespace cf::sim
