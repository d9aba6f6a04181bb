#pragma once
// Samples the dashboard's tests feed its view: a drone flying at x (on y = 0, 10 m up), a shot running.
#include "cf/common/mission/plan.hpp"

namespace cf::dashboard::test {

inline VehicleState flying_at(const std::string& id, double x, double t) {
  VehicleState s;
  s.drone_id = id;
  s.position = Vec3(x, 0, 10);
  s.stamp = t;
  s.flight_state = FlightState::FlyingAuto;
  return s;
}

inline ActionReport running_shot(const std::string& drone, std::uint32_t index, const std::string& shot) {
  ActionReport a;
  a.drone = drone;
  a.index = index;
  a.id = shot;
  a.kind = ActionKind::Shoot;
  a.state = ActionState::Running;
  return a;
}

}  // namespace cf::dashboard::test
