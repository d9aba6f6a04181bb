#pragma once
// The vehicle abstraction layer (after the paper's UAL and Aerostack2's platform pattern): public calls
// are guarded by the flight state machine, and a backend (the simulator's autopilot, or a real one)
// implements the protected hooks. A velocity-setpoint watchdog holds the vehicle when setpoints stop.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cf/common/mission/plan.hpp"
#include "cf/common/result.hpp"

namespace cf::ual {

// Where the setpoint's shot reference is (position, velocity, acceleration; ENU), for a backend whose
// autopilot tracks it with its own controller.
struct TrajectoryTarget {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
};

struct VehicleSettings {
  double watchdog_timeout = 0.5;  // s without a fresh velocity setpoint -> hold
  double state_timeout = 1.0;     // s without autopilot state -> emergency
  double min_takeoff_altitude = 1.0;
};

// What the layer has to tell the drone beyond its state: a command the autopilot refused (asynchronous:
// its answer comes later), the autopilot out of its hands and back (its link, a failsafe, a pilot), or
// its battery failsafe level reached (the drone's low-battery contingency, whatever the autopilot does).
struct VehicleNotice {
  enum class Kind { Refusal, AutopilotLost, AutopilotBack, BatteryLow };
  Kind kind = Kind::Refusal;
  std::string message;
};

class Vehicle {
 public:
  explicit Vehicle(const VehicleSettings& settings) : settings_(settings) {}
  virtual ~Vehicle() = default;
  Vehicle(const Vehicle&) = delete;
  Vehicle& operator=(const Vehicle&) = delete;

  Status take_off(double altitude, double now);
  Status land(double now);
  Status go_to(const Vec3& target, double yaw, double speed, double now);
  // role: what the action flying the setpoint is doing, told to the fleet with the state.
  Status set_velocity(const Vec3& velocity, double yaw_rate, double now, AvoidanceRole role = AvoidanceRole::Transit,
                      const std::optional<TrajectoryTarget>& reference = std::nullopt);
  Status hold(double now);

  // Feeds the backend's state; the flight state follows it.
  void on_backend_state(const VehicleState& state, double now);
  // Watchdogs: setpoint freshness and autopilot liveness. Call at >= 10 Hz.
  void tick(double now);

  [[nodiscard]] FlightState flight_state() const { return flight_state_; }
  // The state as the rest of the drone sees it: the backend's, with the layer's flight state.
  [[nodiscard]] VehicleState state(double now) const;
  [[nodiscard]] bool has_state() const { return has_state_; }
  [[nodiscard]] int watchdog_holds() const { return watchdog_holds_; }
  // The notices since the last call, oldest first.
  [[nodiscard]] std::vector<VehicleNotice> take_notices() { return std::exchange(notices_, {}); }

 protected:
  // The hooks run within a public call: this is its time (mission seconds).
  [[nodiscard]] double now() const { return now_; }
  void notify(VehicleNotice::Kind kind, std::string message) { notices_.push_back({kind, std::move(message)}); }
  // The autopilot is out of the layer's hands (no state, no link): emergency until its state comes back.
  void lose_backend(const std::string& why);
  // Hooks: the backend forgets what it was flying when the autopilot is lost (the autopilot's own failsafe
  // takes over, and what comes back is the autopilot's); how it describes the autopilot in a notice.
  virtual void backend_lost() {}
  [[nodiscard]] virtual std::string backend_description() const { return {}; }
  virtual void backend_arm() = 0;
  virtual void backend_take_off(double altitude) = 0;
  virtual void backend_land() = 0;
  virtual void backend_go_to(const Vec3& target, double yaw, double speed) = 0;
  virtual void backend_velocity(const Vec3& velocity, double yaw_rate,
                                const std::optional<TrajectoryTarget>& reference) = 0;
  virtual void backend_hold() = 0;

 private:
  Status require(bool ok, const std::string& call) const;
  [[nodiscard]] bool airborne() const {
    return flight_state_ == FlightState::FlyingAuto || flight_state_ == FlightState::TakingOff;
  }
  VehicleSettings settings_;
  VehicleState last_{};
  FlightState flight_state_ = FlightState::LandedDisarmed;
  bool has_state_ = false;
  double last_state_time_ = 0.0;
  bool state_lost_ = false;  // the state timed out; the next one brings it back
  double lost_since_ = 0.0;  // the last state before
  bool velocity_mode_ = false;
  bool going_to_ = false;  // flying the autopilot's go-to
  AvoidanceRole setpoint_role_ = AvoidanceRole::Transit;
  double last_setpoint_ = -1e9;
  int watchdog_holds_ = 0;
  double now_ = 0.0;
  std::vector<VehicleNotice> notices_;
};

// What a simulator backend sends to the simulated autopilot; a real backend would speak MAVLink instead.
struct AutopilotCommand {
  enum class Kind { Arm, Disarm, TakeOff, Land, GoTo, Hold };
  Kind kind = Kind::Hold;
  Vec3 target = Vec3::Zero();
  double yaw = 0.0;
  double speed = 0.0;
};

class AutopilotLink {
 public:
  virtual ~AutopilotLink() = default;
  virtual void send_command(const AutopilotCommand& command) = 0;
  virtual void send_velocity(const Vec3& velocity, double yaw_rate) = 0;
};

class SimBackendVehicle final : public Vehicle {
 public:
  SimBackendVehicle(const VehicleSettings& settings, AutopilotLink& link) : Vehicle(settings), link_(link) {}

 protected:
  void backend_arm() override { link_.send_command({AutopilotCommand::Kind::Arm}); }
  void backend_take_off(double altitude) override {
    link_.send_command({AutopilotCommand::Kind::TakeOff, Vec3(0, 0, altitude)});
  }
  void backend_land() override { link_.send_command({AutopilotCommand::Kind::Land}); }
  void backend_go_to(const Vec3& target, double yaw, double speed) override {
    link_.send_command({AutopilotCommand::Kind::GoTo, target, yaw, speed});
  }
  void backend_velocity(const Vec3& velocity, double yaw_rate, const std::optional<TrajectoryTarget>&) override {
    link_.send_velocity(velocity, yaw_rate);
  }
  void backend_hold() override { link_.send_command({AutopilotCommand::Kind::Hold}); }

 private:
  AutopilotLink& link_;
};

}  // namespace cf::ual
