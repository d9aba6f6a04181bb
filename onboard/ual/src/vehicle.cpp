#include "cf/ual/vehicle.hpp"

#include <spdlog/fmt/fmt.h>

#include "cf/common/log.hpp"

namespace cf::ual {

Status Vehicle::require(bool ok, const std::string& call) const {
  if (ok) return {};
  return make_error(call + " refused in flight state " + to_string(flight_state_));
}

Status Vehicle::take_off(double altitude, double now) {
  now_ = now;
  const bool landed = on_ground(flight_state_);
  if (auto st = require(landed && has_state_, "take-off"); !st) return st;
  if (altitude < settings_.min_takeoff_altitude || !std::isfinite(altitude)) {
    return make_error("take-off altitude " + std::to_string(altitude) + " m is below the minimum");
  }
  backend_arm();
  backend_take_off(altitude);
  velocity_mode_ = false;
  going_to_ = false;
  return {};
}

Status Vehicle::land(double now) {
  now_ = now;
  if (auto st = require(airborne(), "land"); !st) return st;
  backend_land();
  velocity_mode_ = false;
  going_to_ = false;
  return {};
}

Status Vehicle::go_to(const Vec3& target, double yaw, double speed, double now) {
  now_ = now;
  if (auto st = require(flight_state_ == FlightState::FlyingAuto, "go-to"); !st) return st;
  if (!all_finite(target) || !std::isfinite(yaw) || !std::isfinite(speed))
    return make_error("go-to with non-finite values");
  backend_go_to(target, yaw, speed);
  velocity_mode_ = false;
  going_to_ = true;
  return {};
}

Status Vehicle::set_velocity(const Vec3& velocity, double yaw_rate, double now, AvoidanceRole role,
                             const std::optional<TrajectoryTarget>& reference) {
  now_ = now;
  if (auto st = require(flight_state_ == FlightState::FlyingAuto, "velocity setpoint"); !st) return st;
  if (!all_finite(velocity) || !std::isfinite(yaw_rate)) return make_error("velocity setpoint with non-finite values");
  if (reference && !(all_finite(reference->position) && all_finite(reference->velocity) &&
                     all_finite(reference->acceleration)))
    return make_error("velocity setpoint with a non-finite reference");
  backend_velocity(velocity, yaw_rate, reference);
  velocity_mode_ = true;
  last_setpoint_ = now;
  setpoint_role_ = role;
  going_to_ = false;
  return {};
}

Status Vehicle::hold(double now) {
  now_ = now;
  if (auto st = require(flight_state_ == FlightState::FlyingAuto, "hold"); !st) return st;
  backend_hold();
  velocity_mode_ = false;
  going_to_ = false;
  return {};
}

void Vehicle::on_backend_state(const VehicleState& state, double now) {
  // Back when the backend says more than its own emergency (a MAVLink position may come before the
  // heartbeat that says what the autopilot is in).
  if (state_lost_ && state.flight_state != FlightState::Emergency) {
    state_lost_ = false;
    const std::string backend = backend_description();
    notify(VehicleNotice::Kind::AutopilotBack,
           fmt::format("the autopilot's state is back after {:.1f} s: {}{}", now - lost_since_,
                       to_string(state.flight_state), backend.empty() ? "" : " (" + backend + ")"));
  }
  last_ = state;
  has_state_ = true;
  last_state_time_ = now;
  flight_state_ = state.flight_state;
}

void Vehicle::tick(double now) {
  now_ = now;
  if (velocity_mode_ && now - last_setpoint_ > settings_.watchdog_timeout) {
    velocity_mode_ = false;
    going_to_ = false;
    ++watchdog_holds_;
    spdlog::warn("no velocity setpoint for {:.2f} s: holding position", now - last_setpoint_);
    if (flight_state_ == FlightState::FlyingAuto) backend_hold();
  }
  if (has_state_ && now - last_state_time_ > settings_.state_timeout && flight_state_ != FlightState::Emergency) {
    const std::string why = fmt::format("no autopilot state for {:.2f} s: emergency", now - last_state_time_);
    spdlog::error("{}", why);
    lose_backend(why);
  }
}

void Vehicle::lose_backend(const std::string& why) {
  flight_state_ = FlightState::Emergency;
  velocity_mode_ = false;
  going_to_ = false;
  if (state_lost_) return;
  state_lost_ = true;
  lost_since_ = last_state_time_;
  backend_lost();
  notify(VehicleNotice::Kind::AutopilotLost, why);
}

VehicleState Vehicle::state(double now) const {
  VehicleState s = last_;
  s.flight_state = flight_state_;
  s.setpoint_fresh = velocity_mode_ && now - last_setpoint_ <= settings_.watchdog_timeout;
  // What it is doing: its setpoints say; without them it flies the autopilot's go-to, or hovers.
  if (s.flight_state != FlightState::FlyingAuto) {
    s.role = AvoidanceRole::Idle;
  } else if (s.setpoint_fresh) {
    s.role = setpoint_role_;
  } else {
    s.role = going_to_ && !velocity_mode_ ? AvoidanceRole::Transit : AvoidanceRole::Idle;
  }
  return s;
}

}  // namespace cf::ual
