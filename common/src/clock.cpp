#include "cf/common/clock.hpp"

#include <time.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace cf {

std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::int64_t process_start_wall_ns() {
  const std::int64_t now = wall_now_ns();
  std::ifstream stat("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  // Field 22, starttime, in clock ticks since boot; the fields after the command name, which may hold
  // spaces and parentheses, follow its last ')'.
  const auto close = text.rfind(')');
  if (close == std::string::npos) return now;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  for (int k = 3; k < 22 && fields >> field; ++k) {
  }
  long long start_ticks = 0;
  timespec boot{};
  const long ticks_per_s = ::sysconf(_SC_CLK_TCK);
  if (!(fields >> start_ticks) || ticks_per_s <= 0 || ::clock_gettime(CLOCK_BOOTTIME, &boot) != 0) return now;
  const std::int64_t since_boot_ns = std::int64_t{boot.tv_sec} * 1'000'000'000 + boot.tv_nsec;
  const std::int64_t age_ns = since_boot_ns - start_ticks * (1'000'000'000 / ticks_per_s);
  return age_ns >= 0 ? now - age_ns : now;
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
