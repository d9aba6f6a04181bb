#include "cf/simulator/targets.hpp"

namespace cf::sim {

TargetModel::TargetModel(const TargetSpec& spec) : spec_(spec), motion_(spec) {
  if (spec.start_event.empty()) start_ = 0.0;
}

void TargetModel::start(double t) {
  if (start_ < 0) start_ = t;
}

Vec3 TargetModel::position(double t) const {
  return motion_.position(start_ >= 0 ? t - start_ : 0.0);
}

Vec3 TargetModel::velocity(double t) const {
  return start_ >= 0 ? motion_.velocity(t - start_) : Vec3::Zero();
}

bool TargetModel::hidden(double t) const {
  if (start_ < 0) return false;
  const double since = t - start_;
  for (const auto& h : spec_.hidden) {
    if (since >= h.after && since < h.after + h.duration) return true;
  }
  return false;
}

GpsDevice::GpsDevice(double rate, double delay, double sigma, double velocity_sigma, unsigned seed)
    : period_(1.0 / rate), delay_(delay), sigma_(sigma), velocity_sigma_(velocity_sigma), rng_(seed) {}

void GpsDevice::sample(double now, const Vec3& truth, const Vec3& velocity) {
  if (now < next_) return;
  next_ = std::max(next_ + period_, now);
  GpsFix fix;
  fix.taken_at = now;
  fix.sigma = sigma_;
  fix.position = truth + sigma_ * Vec3(noise_(rng_), noise_(rng_), 0.5 * noise_(rng_));
  fix.velocity_sigma = velocity_sigma_;
  fix.velocity = velocity + velocity_sigma_ * Vec3(noise_(rng_), noise_(rng_), noise_(rng_));
  queue_.push_back(fix);
}

std::vector<GpsFix> GpsDevice::deliver(double now) {
  std::vector<GpsFix> out;
  while (!queue_.empty() && queue_.front().taken_at + delay_ <= now) {
    out.push_back(queue_.front());
    queue_.pop_front();
  }
  return out;
}

}  // namespace cf::sim
