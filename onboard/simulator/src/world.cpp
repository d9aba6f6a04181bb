#include "cf/simulator/world.hpp"

#include <algorithm>

namespace cf::sim {

SimDrone::SimDrone(const DroneSpec& spec, const SimSettings& settings, unsigned seed)
    : id(spec.id),
      model(settings.limits, BatteryModel{spec.endurance, settings.battery_effort_gain, 0.03}, spec.home, spec.battery),
      autopilot(model, settings.autopilot),
      gimbal(settings.gimbal),
      settings_(settings),
      gps_noise_(spec.gps_noise),
      faults_(spec.faults),
      fault_applied_(spec.faults.size(), false),
      last_fix_(spec.home),
      rng_(seed) {
  gimbal.reset(model.attitude());
}

void SimDrone::command_gimbal(const Vec3& rate, double now) {
  gimbal_rate_cmd_ = rate;
  gimbal_cmd_stamp_ = now;
}

void SimDrone::step(double now, double dt) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const SimFault& f = faults_[i];
    if (fault_applied_[i] || now < f.at || f.kind != SimFault::Kind::BatteryDrop) continue;
    fault_applied_[i] = true;
    model.set_battery(std::min(model.battery(), f.battery));
  }
  autopilot.step(now, dt);
  // A gimbal controller without fresh commands holds the camera's inertial attitude.
  const bool fresh = now - gimbal_cmd_stamp_ <= settings_.gimbal_command_timeout;
  gimbal.step(dt, fresh ? gimbal_rate_cmd_ : Vec3::Zero(), model.attitude());
}

bool SimDrone::fault_active(SimFault::Kind kind, double now) const {
  return std::any_of(faults_.begin(), faults_.end(), [&](const SimFault& f) { return f.active(kind, now); });
}

VehicleState SimDrone::sensed(double now) {
  VehicleState s;
  s.drone_id = id;
  s.stamp = now;
  s.position = model.position() + gps_noise_ * Vec3(noise_(rng_), noise_(rng_), 1.5 * noise_(rng_));
  s.velocity = model.velocity();
  s.attitude = model.attitude();
  s.yaw = model.yaw();
  s.battery = model.battery();
  s.gps_fix = gps_noise_ <= 0.05 ? cf::GpsFix::Rtk : cf::GpsFix::Fix3D;
  s.satellites = 14;
  s.hdop = 0.7;
  if (gps_lost(now)) {
    s.position = Vec3(last_fix_.x(), last_fix_.y(), model.position().z());
    s.gps_fix = cf::GpsFix::NoFix;
    s.satellites = 2;
    s.hdop = 99.0;
  } else {
    last_fix_ = s.position;
  }
  s.flight_state = autopilot.flight_state();
  return s;
}

SimWorld::SimWorld(const Mission& mission, const SimSettings& settings) {
  unsigned seed = settings.seed;
  const auto& only = settings.only_vehicles;
  for (const auto& d : mission.drones) {
    const bool served = !only || std::find(only->begin(), only->end(), d.id) != only->end();
    if (served) drones_.push_back(std::make_unique<SimDrone>(d, settings, seed));
    ++seed;
  }
  for (const auto& t : mission.targets) {
    if (!t.has_sim) continue;
    targets_.emplace_back(t);
    if (settings.target_devices)
      devices_.emplace_back(settings.gps_rate, settings.gps_delay, t.gps_noise, t.gps_velocity_noise, seed);
    ++seed;
  }
}

void SimWorld::step(double now, double dt) {
  for (auto& d : drones_) d->step(now, dt);
  for (std::size_t i = 0; i < devices_.size(); ++i)
    devices_[i].sample(now, targets_[i].position(now), targets_[i].velocity(now));
}

void SimWorld::on_event(const std::string& event_id, double time) {
  for (auto& t : targets_) {
    if (t.spec().start_event == event_id) t.start(time);
  }
}

std::vector<TargetFix> SimWorld::deliver_fixes(double now) {
  std::vector<TargetFix> out;
  for (std::size_t i = 0; i < devices_.size(); ++i) {
    for (const auto& f : devices_[i].deliver(now)) out.push_back({targets_[i].spec().id, f});
  }
  return out;
}

SimDrone* SimWorld::drone(const std::string& id) {
  for (auto& d : drones_) {
    if (d->id == id) return d.get();
  }
  return nullptr;
}

}  // namespace cf::sim
