#pragma once
// Moving targets along their mission route, each carrying a GPS device that takes noisy fixes at a fixed
// rate and delivers them after a link delay (the paper's device: 10 Hz, below 100 ms).
#include <deque>
#include <random>

#include "cf/common/mission/mission.hpp"
#include "cf/common/shots/target_motion.hpp"

namespace cf::sim {

class TargetModel {
 public:
  explicit TargetModel(const TargetSpec& spec);
  void start(double t);  // begins moving (its start event happened at t)
  [[nodiscard]] Vec3 position(double t) const;
  [[nodiscard]] Vec3 velocity(double t) const;
  // Out of every camera's sight at t (the mission's sim.hidden intervals); its GPS device goes on.
  [[nodiscard]] bool hidden(double t) const;
  [[nodiscard]] const TargetSpec& spec() const { return spec_; }
  [[nodiscard]] bool started() const { return start_ >= 0; }

 private:
  TargetSpec spec_;
  TargetMotion motion_;
  double start_ = -1.0;
};

struct GpsFix {
  double taken_at = 0.0;
  Vec3 position = Vec3::Zero();
  double sigma = 0.0;
  Vec3 velocity = Vec3::Zero();  // Doppler, as a receiver measures it
  double velocity_sigma = 0.0;
};

// A GPS receiver on a target: position with white noise (vertical half the horizontal), and velocity from
// Doppler with a noise of its own, far smaller (as u-blox receivers give it).
class GpsDevice {
 public:
  GpsDevice(double rate, double delay, double sigma, double velocity_sigma, unsigned seed);
  void sample(double now, const Vec3& truth, const Vec3& velocity);
  // Fixes whose delivery time has come, oldest first.
  std::vector<GpsFix> deliver(double now);

 private:
  double period_, delay_, sigma_, velocity_sigma_;
  double next_ = 0.0;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::deque<GpsFix> queue_;
};

}  // namespace cf::sim
