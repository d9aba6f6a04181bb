#include "cf/simulator/multirotor.hpp"

#include <algorithm>

namespace cf::sim {

MultirotorModel::MultirotorModel(const VehicleLimits& limits, const BatteryModel& battery, const Vec3& home,
                                 double charge)
    : limits_(limits), battery_(battery), p_(home), charge_(charge), ground_(home.z()) {}

void MultirotorModel::step(double dt, const Vec3& velocity_setpoint, double yaw_rate_setpoint, bool armed) {
  Vec3 sp = armed ? velocity_setpoint : Vec3::Zero();
  const double h = sp.head<2>().norm();
  if (h > limits_.max_horizontal_speed) sp.head<2>() *= limits_.max_horizontal_speed / h;
  sp.z() = std::clamp(sp.z(), -limits_.max_descent_rate, limits_.max_climb_rate);
  if (on_ground_ && sp.z() <= 0.0) sp = Vec3::Zero();  // on the ground only a climb gets it moving

  Vec3 a = (sp - v_) / limits_.velocity_time_constant;
  if (a.norm() > limits_.max_acceleration) a *= limits_.max_acceleration / a.norm();
  a_ = a;
  v_ += a * dt;
  p_ += v_ * dt;
  on_ground_ = p_.z() <= ground_ + 1e-3 && v_.z() <= 0.0;
  if (on_ground_) {
    p_.z() = ground_;
    v_ = Vec3::Zero();
    a_ = Vec3::Zero();
  }

  const double yr_sp =
      (armed && !on_ground_) ? std::clamp(yaw_rate_setpoint, -limits_.max_yaw_rate, limits_.max_yaw_rate) : 0.0;
  yaw_rate_ += (yr_sp - yaw_rate_) * std::min(1.0, dt / limits_.yaw_time_constant);
  yaw_ = wrap_angle(yaw_ + yaw_rate_ * dt);

  if (armed) {
    const double speed_effort = std::pow(v_.head<2>().norm() / limits_.max_horizontal_speed, 2);
    const double climb_effort = std::max(0.0, v_.z()) / limits_.max_climb_rate;
    const double effort =
        on_ground_ ? battery_.idle_fraction : 1.0 + battery_.effort_gain * (speed_effort + climb_effort);
    charge_ = std::max(0.0, charge_ - effort * dt / battery_.endurance);
  }
}

Quat MultirotorModel::attitude() const {
  constexpr double g = 9.81;
  const Vec3 a_body = yaw_rotation(-yaw_) * a_;
  const double pitch = std::atan2(a_body.x(), g);  // accelerating forward pitches the nose down
  const double roll = std::atan2(-a_body.y(), g);  // accelerating left rolls left
  return Quat(Eigen::AngleAxisd(yaw_, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

void SimAutopilot::arm(double now) {
  if (mode_ == AutopilotMode::Disarmed && model_.on_ground()) {
    mode_ = AutopilotMode::Idle;
    landed_since_ = now;
  }
}

void SimAutopilot::disarm() {
  if (model_.on_ground()) mode_ = AutopilotMode::Disarmed;
}

void SimAutopilot::take_off(double altitude, double now) {
  arm(now);
  if (mode_ != AutopilotMode::Idle) return;
  target_ = model_.position();
  target_.z() = model_.ground_height() + altitude;
  target_yaw_ = model_.yaw();
  mode_ = AutopilotMode::TakeOff;
  taking_off_ = true;
  takeoff_at_ = now;
}

void SimAutopilot::land() {
  if (mode_ == AutopilotMode::Disarmed || mode_ == AutopilotMode::Idle) return;
  target_ = model_.position();
  mode_ = AutopilotMode::Land;
}

void SimAutopilot::go_to(const Vec3& target, double yaw, double speed) {
  if (model_.on_ground() || mode_ == AutopilotMode::Land || mode_ == AutopilotMode::Disarmed) return;
  target_ = target;
  target_yaw_ = yaw;
  speed_ = speed;
  mode_ = AutopilotMode::Position;
}

void SimAutopilot::hold() {
  if (model_.on_ground() || mode_ == AutopilotMode::Land || mode_ == AutopilotMode::Disarmed) return;
  target_ = model_.position();
  target_yaw_ = model_.yaw();
  speed_ = 0.0;
  mode_ = AutopilotMode::Hold;
}

void SimAutopilot::velocity(const Vec3& v, double yaw_rate, double now) {
  if (model_.on_ground() || mode_ == AutopilotMode::Land || mode_ == AutopilotMode::Disarmed || taking_off_) return;
  v_sp_ = v;
  yaw_rate_sp_ = yaw_rate;
  last_setpoint_ = now;
  mode_ = AutopilotMode::Velocity;
}

Vec3 SimAutopilot::approach(const Vec3& target, double speed) const {
  const Vec3 e = target - model_.position();
  const double d = e.norm();
  if (d < 1e-6) return Vec3::Zero();
  const double cruise = speed > 0 ? speed : 5.0;
  const double v = std::min({cruise, s_.position_gain * d, std::sqrt(2.0 * 2.0 * d)});  // brake at 2 m/s^2
  return e / d * v;
}

double SimAutopilot::yaw_rate_to(double yaw) const {
  return s_.yaw_gain * wrap_angle(yaw - model_.yaw());
}

void SimAutopilot::step(double now, double dt) {
  Vec3 v = Vec3::Zero();
  double yr = 0.0;
  switch (mode_) {
    case AutopilotMode::Disarmed:
    case AutopilotMode::Idle:
      break;
    case AutopilotMode::TakeOff:
      if (now - takeoff_at_ < s_.takeoff_delay) break;  // spooling up
      v = approach(target_, s_.takeoff_speed);
      if (std::abs(model_.position().z() - target_.z()) < s_.arrival_radius) {
        mode_ = AutopilotMode::Hold;
        taking_off_ = false;
      }
      break;
    case AutopilotMode::Position:
    case AutopilotMode::Hold:
      v = approach(target_, speed_);
      yr = yaw_rate_to(target_yaw_);
      break;
    case AutopilotMode::Velocity:
      if (now - last_setpoint_ > s_.offboard_timeout) {
        hold();
        break;
      }
      v = v_sp_;
      yr = yaw_rate_sp_;
      break;
    case AutopilotMode::Land: {
      v = approach(Vec3(target_.x(), target_.y(), model_.position().z()), 1.0);
      const double height = model_.position().z() - model_.ground_height();
      v.z() = -(height > s_.landing_low_altitude ? s_.landing_speed : s_.landing_speed_low);
      if (model_.on_ground()) {
        if (landed_since_ < 0) landed_since_ = now;
        if (now - landed_since_ >= s_.auto_disarm_delay) {
          mode_ = AutopilotMode::Disarmed;
          landed_since_ = -1.0;
        }
      } else {
        landed_since_ = -1.0;
      }
      break;
    }
  }
  model_.step(dt, v, yr, armed());
}

FlightState SimAutopilot::flight_state() const {
  switch (mode_) {
    case AutopilotMode::Disarmed:
      return FlightState::LandedDisarmed;
    case AutopilotMode::Idle:
      return FlightState::LandedArmed;
    case AutopilotMode::TakeOff:
      return FlightState::TakingOff;
    case AutopilotMode::Land:
      return FlightState::Landing;
    default:
      return FlightState::FlyingAuto;
  }
}

}  // namespace cf::sim
