#include "cf/common/clock.hpp"

namespace cf {

std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

ScaledClock::ScaledClock(std::int64_t epoch_ns, double rate) : epoch_ns_(epoch_ns), rate_(rate > 0.0 ? rate : 1.0) {}

double ScaledClock::now() const {
  return static_cast<double>(wall_now_ns() - epoch_ns_) * 1e-9 * rate_;
}

Clock::WallTime ScaledClock::wall_at(double mission_time) const {
  const auto ns = epoch_ns_ + static_cast<std::int64_t>(mission_time / rate_ * 1e9);
  return WallTime(std::chrono::duration_cast<WallTime::duration>(std::chrono::nanoseconds(ns)));
}

}  // namespace cf
