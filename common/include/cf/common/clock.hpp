#pragma once
// The mission clock. Components read time only through Clock: mission seconds since mission start.
// ScaledClock runs `rate` times faster than the wall clock from a shared epoch; every process of a run
// gets the same epoch and rate, so they agree on mission time without exchanging messages (on one host,
// or on hosts whose system clocks are synchronised, as they must be for real flights anyway).
#include <chrono>
#include <cstdint>

namespace cf {

class Clock {
 public:
  using WallTime = std::chrono::system_clock::time_point;
  virtual ~Clock() = default;
  [[nodiscard]] virtual double now() const = 0;
  // Wall-clock instant at which the mission clock reads `mission_time`.
  [[nodiscard]] virtual WallTime wall_at(double mission_time) const = 0;
  [[nodiscard]] virtual double rate() const = 0;
};

class ScaledClock final : public Clock {
 public:
  // epoch_ns: wall time (ns since the Unix epoch) at mission time 0. rate 1 is the system clock.
  ScaledClock(std::int64_t epoch_ns, double rate);
  [[nodiscard]] double now() const override;
  [[nodiscard]] WallTime wall_at(double mission_time) const override;
  [[nodiscard]] double rate() const override { return rate_; }
  [[nodiscard]] std::int64_t epoch_ns() const { return epoch_ns_; }

 private:
  std::int64_t epoch_ns_;
  double rate_;
};

std::int64_t wall_now_ns();
// Wall time (ns since the Unix epoch) at which this process was started (exec'd), from the kernel's
// record (10 ms ticks): a command's latency counted from the request, its own loading included. The
// current time if the kernel does not say.
std::int64_t process_start_wall_ns();

}  // namespace cf
