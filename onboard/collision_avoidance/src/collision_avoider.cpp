#include "cf/collision_avoidance/collision_avoider.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cf::avoidance {

double avoidance_share(AvoidanceRole own, const NeighbourState& other, double age, double distance,
                       const AvoidanceSettings& s) {
  if (other.flight_state != FlightState::FlyingAuto) return 1.0;
  const bool own_shooting = own == AvoidanceRole::Shooting;
  const bool other_shooting = other.role == AvoidanceRole::Shooting;
  if (own_shooting == other_shooting) return 0.5;
  if (other_shooting) return 1.0;
  const bool given = age <= s.right_of_way_age && distance >= s.min_separation;
  return given ? 0.0 : 0.5;
}

void CollisionAvoider::on_neighbour(const std::string& id, const NeighbourState& state) {
  auto [it, inserted] = neighbours_.try_emplace(id, state);
  if (inserted) return;
  if (state.stamp < it->second.stamp) {
    ++reordered_;
    return;
  }
  it->second = state;
}

AvoidanceDecision CollisionAvoider::step(const VehicleState& own, const Vec3& wanted, AvoidanceRole role, double now) {
  AvoidanceDecision d;
  planes_.clear();
  plane_owners_.clear();
  const Vec3 own_position = own.position + own.velocity * std::max(0.0, now - own.stamp);
  double soonest = std::numeric_limits<double>::infinity();
  for (auto it = neighbours_.begin(); it != neighbours_.end();) {
    const NeighbourState& n = it->second;
    const double age = std::max(0.0, now - n.stamp);
    if (age > s_.neighbour_timeout) {
      it = neighbours_.erase(it);
      continue;
    }
    const std::string& id = it->first;
    ++it;
    if (on_ground(n.flight_state) || id == own.drone_id) continue;
    const Vec3 relative = n.position + n.velocity * age - own_position;
    if (relative.norm() > s_.range) continue;
    ++d.neighbours;
    // The older the state, the further the neighbour may be from where its velocity takes it.
    const double radius = s_.min_separation + s_.buffer + s_.age_inflation * age;
    const double share = avoidance_share(role, n, age, relative.norm(), s_);
    if (share <= 0.0) continue;  // it gives way: no conflict of this drone's
    planes_.push_back(orca_plane({relative, n.velocity, radius, share}, own.velocity, s_.orca));
    const ClosestApproach ca = closest_approach(relative, n.velocity - wanted, s_.orca.time_horizon);
    plane_owners_.push_back({id, relative.norm(), ca});
    if (ca.distance < radius && ca.time < soonest) {
      soonest = ca.time;
      d.other = id;
      d.time_to_closest = ca.time;
      d.closest_distance = ca.distance;
      d.distance = relative.norm();
    }
  }
  const double wanted_speed = wanted.norm();
  const Vec3 capped = wanted_speed > s_.max_speed ? Vec3(wanted * (s_.max_speed / wanted_speed)) : wanted;
  // ORCA's half-planes are built about the current velocities, so they also cut wanted velocities that
  // pass every neighbour wide (a drone setting off, turning onto its next leg): only a straight-line
  // conflict of the wanted velocity within the horizon engages avoidance, and then against every
  // neighbour's plane. Flying on as it wants, a drone keeps the radius from every neighbour that flies
  // straight on, for the horizon.
  d.velocity = d.other.empty() ? capped : solve_velocity(planes_, wanted, s_.max_speed);
  const bool conflict = !d.other.empty();
  if (conflict) {
    last_conflict_ = now;
    last_other_ = d.other;
  }
  d.active = now - last_conflict_ <= s_.hold_time && !last_other_.empty();
  if (d.active && d.other.empty()) {  // held: still the last conflict's drone, at its distance now
    d.other = last_other_;
    for (const auto& o : plane_owners_) {
      if (o.id == d.other) d.distance = o.distance;
    }
  }
  if (!d.active) last_other_.clear();
  return d;
}

}  // namespace cf::avoidance
