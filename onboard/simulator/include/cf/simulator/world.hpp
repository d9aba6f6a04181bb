#pragma once
// The simulated world of one mission: every drone (vehicle, autopilot, gimbal, camera) and every target
// with its GPS device. Pure logic, stepped on the mission clock by the simulator component.
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/simulator/gimbal.hpp"
#include "cf/simulator/multirotor.hpp"
#include "cf/simulator/targets.hpp"

namespace cf::sim {

struct SimSettings {
  VehicleLimits limits;
  AutopilotSettings autopilot;
  GimbalLimits gimbal;
  double battery_effort_gain = 0.3;
  double gps_rate = 10.0;
  double gps_delay = 0.1;
  double gimbal_command_timeout = 0.3;
  unsigned seed = 1;
  // The drones whose vehicles this simulator is (none: every drone of the mission). A host of a
  // several-host run simulates its own vehicle only; each drone keeps the noise seed it has in a
  // whole-fleet run.
  std::optional<std::vector<std::string>> only_vehicles;
  // Whether it is the targets' GPS devices: a drone host's simulator moves the targets (its camera
  // films them) but another simulator takes their fixes.
  bool target_devices = true;
};

struct CameraSim {
  bool recording = false;
  double zoom = 1.0;
  bool autofocus = true;
  std::uint32_t iso = 100;
  int white_balance = 0;
  std::string shot_id;
  double recording_since = -1.0;
};

class SimDrone {
 public:
  SimDrone(const DroneSpec& spec, const SimSettings& settings, unsigned seed);
  SimDrone(const SimDrone&) = delete;
  SimDrone& operator=(const SimDrone&) = delete;

  void step(double now, double dt);
  void command_gimbal(const Vec3& rate, double now);
  // What the autopilot reports: the true state seen through its GPS (noise of the mission's gps_noise).
  // During an injected GPS loss: no fix, and the horizontal position frozen at the last fix (what an
  // estimator without GPS can still say), the height from the barometer.
  [[nodiscard]] VehicleState sensed(double now);
  [[nodiscard]] bool gps_lost(double now) const { return fault_active(SimFault::Kind::GpsLoss, now); }
  // Its autopilot's pre-arm checks fail: it will not arm (an injected fault).
  [[nodiscard]] bool arming_refused(double now) const { return fault_active(SimFault::Kind::ArmingRefused, now); }
  // The link between its companion computer and its autopilot is cut: nothing passes either way.
  [[nodiscard]] bool autopilot_link_lost(double now) const {
    return fault_active(SimFault::Kind::AutopilotLinkLoss, now);
  }

  std::string id;
  MultirotorModel model;
  SimAutopilot autopilot;
  GimbalModel gimbal;
  CameraSim camera;

 private:
  [[nodiscard]] bool fault_active(SimFault::Kind kind, double now) const;
  SimSettings settings_;
  double gps_noise_;
  std::vector<SimFault> faults_;
  std::vector<bool> fault_applied_;
  Vec3 last_fix_ = Vec3::Zero();
  Vec3 gimbal_rate_cmd_ = Vec3::Zero();
  double gimbal_cmd_stamp_ = -1e9;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

struct TargetFix {
  std::string target_id;
  GpsFix fix;
};

class SimWorld {
 public:
  SimWorld(const Mission& mission, const SimSettings& settings);
  void step(double now, double dt);
  void on_event(const std::string& event_id, double time);
  std::vector<TargetFix> deliver_fixes(double now);

  SimDrone* drone(const std::string& id);
  std::vector<std::unique_ptr<SimDrone>>& drones() { return drones_; }
  std::vector<TargetModel>& targets() { return targets_; }

 private:
  std::vector<std::unique_ptr<SimDrone>> drones_;
  std::vector<TargetModel> targets_;
  std::vector<GpsDevice> devices_;
};

}  // namespace cf::sim
