#pragma once
// The shot executor component of one drone: orders from the scheduler in, vehicle calls, velocity
// setpoints, gimbal rates and camera commands out, at the control rate of the mission clock.
#include <memory>
#include <optional>

#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/shot_executor/manual_gimbal.hpp"
#include "cf/shot_executor/shot_executor.hpp"

namespace cf::executor {

class ShotExecutorComponent final : public Component {
 public:
  ShotExecutorComponent(ComponentContext& ctx, std::string drone_id) : ctx_(ctx), drone_id_(std::move(drone_id)) {}
  Status configure() override;
  Status activate() override;
  void deactivate() override {}

 private:
  void control_step();
  void take_pending_order();
  void publish(ExecutorOutputs& out);
  [[nodiscard]] Inputs inputs() const;
  void on_warning(const msg::ConflictWarning& w);

  ComponentContext& ctx_;
  std::string drone_id_;
  std::unique_ptr<ShotExecutor> executor_;
  ManualGimbal manual_{1.0};  // the director's hand, over the executor's gimbal and lens
  double control_period_ = 0.02;
  std::optional<VehicleState> vehicle_;
  std::optional<ExecutorOrder> pending_order_;  // received before the first vehicle state
  Mat3 camera_ = Mat3::Identity();
  bool has_gimbal_ = false;
  bool gimbal_at_limit_ = false;
  std::uint64_t seq_ = 0;
  TargetTracks targets_;
  std::optional<VisualFix> vision_;  // the latest image's blobs, once a visual detector reports
  AvoidanceCommand avoidance_;
  double avoidance_until_ = -1e9;  // mission time the latest enforced warning stops counting
  double warning_timeout_ = 0.3;
  double preferred_period_ = 0.05;  // the avoidance's rate is enough; every receiver pays for each sample
  double last_preferred_ = -1e9;
  std::optional<VehicleRefusal> refusal_;  // the vehicle layer's latest

  // Reads
  std::unique_ptr<Reader<msg::ExecutorCommand>> executor_command_in_;
  std::unique_ptr<Reader<msg::DroneState>> vehicle_state_in_;
  std::unique_ptr<Reader<msg::GimbalState>> gimbal_state_in_;
  std::unique_ptr<Reader<msg::TargetEstimate>> target_estimate_in_;
  std::unique_ptr<Reader<msg::ImageDetections>> image_detections_in_;
  std::unique_ptr<Reader<msg::ConflictWarning>> conflict_warning_in_;
  std::unique_ptr<Reader<msg::VehicleRefusal>> vehicle_refusal_in_;
  std::unique_ptr<Reader<msg::GimbalOverride>> gimbal_override_in_;  // the director's, from the ground
  // Writes
  std::unique_ptr<Writer<msg::VehicleCommand>> vehicle_command_out_;
  std::unique_ptr<Writer<msg::VelocitySetpoint>> velocity_setpoint_out_;
  std::unique_ptr<Writer<msg::VelocitySetpoint>> preferred_velocity_out_;
  std::unique_ptr<Writer<msg::GimbalCommand>> gimbal_command_out_;
  std::unique_ptr<Writer<msg::CameraCommand>> camera_command_out_;
  std::unique_ptr<Writer<msg::ExecutorStatus>> executor_status_out_;
};

}  // namespace cf::executor
