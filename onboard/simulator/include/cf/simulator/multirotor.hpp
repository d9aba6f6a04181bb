#pragma once
// A multirotor as its autopilot presents it: it follows velocity setpoints through a first-order response
// with velocity and acceleration limits, tilts with its acceleration, and drains its battery in proportion
// to flight time and effort. SimAutopilot adds the autopilot's own modes (take-off, land, go-to, hold).
#include <random>

#include "cf/common/geometry.hpp"
#include "cf/common/mission/plan.hpp"

namespace cf::sim {

struct VehicleLimits {
  double max_horizontal_speed = 10.0;
  double max_climb_rate = 3.0;
  double max_descent_rate = 2.0;
  double max_acceleration = 4.0;
  double velocity_time_constant = 0.3;
  double max_yaw_rate = 1.5;
  double yaw_time_constant = 0.15;
};

struct BatteryModel {
  double endurance = 1200.0;    // s of hover on a full battery
  double effort_gain = 0.3;     // extra drain at full speed / full climb, relative to hover
  double idle_fraction = 0.03;  // drain on the ground while armed, relative to hover
};

class MultirotorModel {
 public:
  MultirotorModel(const VehicleLimits& limits, const BatteryModel& battery, const Vec3& home, double charge);
  void step(double dt, const Vec3& velocity_setpoint, double yaw_rate_setpoint, bool armed);

  [[nodiscard]] const Vec3& position() const { return p_; }
  [[nodiscard]] const Vec3& velocity() const { return v_; }
  [[nodiscard]] const Vec3& acceleration() const { return a_; }
  [[nodiscard]] double yaw() const { return yaw_; }
  [[nodiscard]] double yaw_rate() const { return yaw_rate_; }
  [[nodiscard]] double battery() const { return charge_; }
  [[nodiscard]] bool on_ground() const { return on_ground_; }
  [[nodiscard]] double ground_height() const { return ground_; }
  // Body attitude: yaw, then pitch and roll that tilt the thrust toward the acceleration.
  [[nodiscard]] Quat attitude() const;
  void set_battery(double charge) { charge_ = charge; }

 private:
  VehicleLimits limits_;
  BatteryModel battery_;
  Vec3 p_, v_ = Vec3::Zero(), a_ = Vec3::Zero();
  double yaw_ = 0.0, yaw_rate_ = 0.0;
  double charge_;
  double ground_;
  bool on_ground_ = true;
};

struct AutopilotSettings {
  double takeoff_delay = 0.0;  // s armed on the ground before a take-off climbs (an autopilot's spool-up)
  double takeoff_speed = 2.0;
  double landing_speed = 1.0;
  double landing_speed_low = 1.0;     // below landing_low_altitude above the ground
  double landing_low_altitude = 0.0;
  double position_gain = 1.2;
  double yaw_gain = 2.0;
  double auto_disarm_delay = 1.0;
  double offboard_timeout = 1.0;  // velocity mode without setpoints -> hold (as PX4 does)
  double arrival_radius = 0.3;
};

enum class AutopilotMode { Disarmed, Idle, TakeOff, Position, Velocity, Hold, Land };

// The autopilot of the simulated vehicle. Commands mirror a real autopilot's (arm, take-off, land,
// go-to, hold, offboard velocity), so the vehicle layer's simulator backend is a thin translation.
class SimAutopilot {
 public:
  SimAutopilot(MultirotorModel& model, const AutopilotSettings& settings) : model_(model), s_(settings) {}

  void arm(double now);
  void disarm();
  void take_off(double altitude, double now);
  void land();
  void go_to(const Vec3& target, double yaw, double speed);
  void hold();
  void velocity(const Vec3& v, double yaw_rate, double now);
  void step(double now, double dt);
  // How it takes off and lands (an autopilot's own profile: the simulated PX4's and ArduPilot's).
  void set_settings(const AutopilotSettings& settings) { s_ = settings; }
  [[nodiscard]] const AutopilotSettings& settings() const { return s_; }

  [[nodiscard]] FlightState flight_state() const;
  [[nodiscard]] AutopilotMode mode() const { return mode_; }
  [[nodiscard]] bool armed() const { return mode_ != AutopilotMode::Disarmed; }

 private:
  [[nodiscard]] Vec3 approach(const Vec3& target, double speed) const;
  [[nodiscard]] double yaw_rate_to(double yaw) const;
  MultirotorModel& model_;
  AutopilotSettings s_;
  AutopilotMode mode_ = AutopilotMode::Disarmed;
  Vec3 target_ = Vec3::Zero();
  double target_yaw_ = 0.0;
  double speed_ = 0.0;
  Vec3 v_sp_ = Vec3::Zero();
  double yaw_rate_sp_ = 0.0;
  double last_setpoint_ = 0.0;
  double landed_since_ = -1.0;
  bool taking_off_ = false;
  double takeoff_at_ = 0.0;  // when the take-off was ordered
};

}  // namespace cf::sim
