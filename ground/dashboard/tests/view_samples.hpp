#pragma once
// What the dashboard's tests feed its view: a mission's drones, a drone flying at x (on y = 0, 10 m up),
// a shot running.
#include "cf/common/mission/mission.hpp"
#include "cf/common/mission/plan.hpp"

namespace cf::dashboard::test {

// Mission "demo" with drones drone1 .. droneN, nothing else.
inline Mission demo_drones(int n) {
  Mission m;
  m.id = "demo";
  m.drones.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) m.drones[static_cast<std::size_t>(i)].id = "drone" + std::to_string(i + 1);
  return m;
}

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
