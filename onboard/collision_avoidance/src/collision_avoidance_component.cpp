#include "collision_avoidance_component.hpp"

#include "cf/common/log.hpp"
#include "cf/components/convert.hpp"

namespace cf::avoidance {

Status CollisionAvoidanceComponent::configure() {
  ConfigReader r(ctx_.config);
  AvoidanceSettings s;  // NOLINT(readability-identifier-length)
  enforced_ = r.get<bool>("collision_avoidance.enabled");
  period_ = 1.0 / r.get<double>("collision_avoidance.rate");
  wanted_timeout_ = r.get<double>("collision_avoidance.wanted_timeout");
  s.min_separation = r.get<double>("collision_avoidance.min_separation");
  s.buffer = r.get<double>("collision_avoidance.buffer");
  s.age_inflation = r.get<double>("collision_avoidance.age_inflation");
  s.neighbour_timeout = r.get<double>("collision_avoidance.neighbour_timeout");
  s.range = r.get<double>("collision_avoidance.range");
  s.max_speed = r.get<double>("collision_avoidance.max_speed");
  s.hold_time = r.get<double>("collision_avoidance.hold_time");
  s.right_of_way_age = r.get<double>("collision_avoidance.right_of_way_age");
  s.orca.time_horizon = r.get<double>("collision_avoidance.time_horizon");
  s.orca.time_step = r.get<double>("collision_avoidance.time_step");
  s.orca.tie_break_speed = r.get<double>("collision_avoidance.tie_break_speed");
  if (auto st = r.status(); !st) return st;
  if (s.min_separation <= 0 || s.buffer < 0 || s.orca.time_horizon <= 0 || s.orca.time_step <= 0 || s.max_speed <= 0)
    return make_error("collision_avoidance: min_separation, time_horizon, time_step and max_speed must be > 0");
  avoider_ = std::make_unique<CollisionAvoider>(s);

  auto& p = ctx_.participant;
  auto& loop = ctx_.loop;
  fleet_state_in_ = std::make_unique<Reader<msg::DroneState>>(
      p, topics::fleet_state.on_any_vehicle(), loop,
      [this](const msg::DroneState& m) {
        avoider_->on_neighbour(
            m.drone_id(), NeighbourState{convert::from_msg(m.position()), convert::from_msg(m.velocity()), m.stamp(),
                                         convert::from_msg(m.flight_state()), convert::from_msg(m.role())});
      },
      // The others' states are read at the avoidance step: each sample waits for the step (or any earlier
      // wake of its thread) instead of waking the thread, 10 Hz per drone of the fleet (ADR 0010).
      ReaderOptions<msg::DroneState>{[](const auto& m) { return convert::check(m); },
                                     [this](const msg::DroneState& m) { return m.drone_id() != drone_id_; }, false,
                                     period_});
  vehicle_state_in_ = std::make_unique<Reader<msg::DroneState>>(
      p, topics::vehicle_state.on(drone_id_), loop, [this](const msg::DroneState& m) { own_ = convert::from_msg(m); },
      ReaderOptions<msg::DroneState>{[](const auto& m) { return convert::check(m); },
                                     [this](const msg::DroneState& m) { return m.drone_id() == drone_id_; }, false});
  preferred_velocity_in_ = std::make_unique<Reader<msg::VelocitySetpoint>>(
      p, topics::preferred_velocity.on(drone_id_), loop,
      [this](const msg::VelocitySetpoint& m) {
        wanted_ = convert::from_msg(m.velocity());
        wanted_role_ = convert::from_msg(m.role());
        wanted_stamp_ = m.stamp();
      },
      ReaderOptions<msg::VelocitySetpoint>{[](const auto& m) { return convert::check(m); },
                                           [this](const msg::VelocitySetpoint& m) { return m.drone_id() == drone_id_; },
                                           false});
  conflict_warning_out_ = std::make_unique<Writer<msg::ConflictWarning>>(p, topics::conflict_warning.on(drone_id_));
  for (const Status& st : {fleet_state_in_->status(), vehicle_state_in_->status(), preferred_velocity_in_->status(),
                           conflict_warning_out_->status()}) {
    if (!st) return st;
  }
  return {};
}

Status CollisionAvoidanceComponent::activate() {
  ctx_.loop.every(period_, [this] { step(); });
  return {};
}

void CollisionAvoidanceComponent::deactivate() {
  spdlog::info("{} avoidance steps, {} of them in conflict; {} reordered neighbour states ignored", steps_,
               conflict_steps_, avoider_ ? avoider_->reordered() : 0);
}

void CollisionAvoidanceComponent::step() {
  if (!own_) return;
  const double now = ctx_.clock.now();
  // The executor says what it wants; when it is silent, the drone is taken to want to stay where it is.
  const bool fresh = now - wanted_stamp_ <= wanted_timeout_;
  const Vec3 wanted = fresh ? wanted_ : Vec3::Zero();
  const AvoidanceDecision d = avoider_->step(*own_, wanted, fresh ? wanted_role_ : AvoidanceRole::Idle, now);
  ++steps_;
  if (on_ground(own_->flight_state)) {
    if (was_active_) publish(AvoidanceDecision{}, now);
    was_active_ = false;
    return;
  }
  if (d.active) ++conflict_steps_;
  if (d.active && !was_active_) {
    spdlog::info(
        "conflict with {}: {:.1f} m apart, {:.1f} m at the closest in {:.1f} s; avoiding at ({:.2f}, {:.2f}, "
        "{:.2f}) m/s{}",
        d.other, d.distance, d.closest_distance, d.time_to_closest, d.velocity.x(), d.velocity.y(), d.velocity.z(),
        enforced_ ? "" : " (monitoring only)");
  }
  if (!d.active && was_active_) spdlog::info("conflict over");
  if (d.active || was_active_) publish(d, now);
  was_active_ = d.active;
}

void CollisionAvoidanceComponent::publish(const AvoidanceDecision& d, double now) {
  msg::ConflictWarning w;
  w.drone_id(drone_id_);
  w.other_drone(d.other);
  w.active(d.active);
  w.enforced(enforced_);
  w.time_to_closest(d.time_to_closest);
  w.closest_distance(d.closest_distance);
  w.distance(d.distance);
  w.neighbours(static_cast<std::uint32_t>(d.neighbours));
  w.avoidance_velocity(convert::to_msg(d.velocity));
  w.stamp(now);
  conflict_warning_out_->write(w);
}

}  // namespace cf::avoidance
