#pragma once
// The collision-avoidance component of one drone: the fleet's telemetry and this drone's own state and
// wanted velocity in, a conflict warning with the avoidance velocity out, at its own rate.
#include <memory>
#include <optional>

#include "cf/collision_avoidance/collision_avoider.hpp"
#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"

namespace cf::avoidance {

class CollisionAvoidanceComponent final : public Component {
 public:
  CollisionAvoidanceComponent(ComponentContext& ctx, std::string drone_id)
      : ctx_(ctx), drone_id_(std::move(drone_id)) {}
  Status configure() override;
  Status activate() override;
  void deactivate() override;

 private:
  void step();
  void publish(const AvoidanceDecision& d, double now);

  ComponentContext& ctx_;
  std::string drone_id_;
  std::unique_ptr<CollisionAvoider> avoider_;
  double period_ = 0.05;
  double wanted_timeout_ = 0.3;
  bool enforced_ = true;
  std::optional<VehicleState> own_;
  Vec3 wanted_ = Vec3::Zero();
  AvoidanceRole wanted_role_ = AvoidanceRole::Idle;
  double wanted_stamp_ = -1e9;
  bool was_active_ = false;
  std::uint64_t steps_ = 0, conflict_steps_ = 0;

  // Reads
  std::unique_ptr<Reader<msg::DroneState>> fleet_state_in_;
  std::unique_ptr<Reader<msg::DroneState>> vehicle_state_in_;
  std::unique_ptr<Reader<msg::VelocitySetpoint>> preferred_velocity_in_;
  // Writes
  std::unique_ptr<Writer<msg::ConflictWarning>> conflict_warning_out_;
};

}  // namespace cf::avoidance
