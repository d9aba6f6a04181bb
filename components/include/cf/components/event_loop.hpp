#pragma once
// The single thread on which a process's component logic runs: DDS callbacks post samples here, timers
// fire here on the mission clock. Component logic therefore needs no locks.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <vector>

#include "cf/common/clock.hpp"
#include "cf/common/log.hpp"

namespace cf {

class EventLoop {
 public:
  using Task = std::function<void()>;
  using TimerId = std::uint64_t;
  // How the periodic timers kept up. A tick that fires more than its period after it was due missed a
  // slot: its process did not get the CPU (or a task on the loop ran too long), and a control loop
  // measured then measures the machine, not the controller.
  struct Lateness {
    std::uint64_t periodic_ticks = 0;
    std::uint64_t late_ticks = 0;  // fired more than one period after they were due
    double worst = 0.0;            // mission seconds, the latest any periodic tick fired ...
    double worst_at = 0.0;         // ... at this mission time
  };

  explicit EventLoop(const Clock& clock) : clock_(clock) {}

  // Thread-safe. Ignored once the loop has stopped.
  void post(Task task);
  // Calls fn every `period` mission seconds, first at now + period (or at `first_at` when given).
  TimerId every(double period, Task fn);
  // Calls fn once when the mission clock reaches `mission_time` (at once if it has passed).
  TimerId at(double mission_time, Task fn);
  void cancel(TimerId id);

  void run();   // returns after stop()
  void stop();  // thread-safe
  [[nodiscard]] const Clock& clock() const { return clock_; }
  [[nodiscard]] double now() const { return clock_.now(); }
  [[nodiscard]] Lateness lateness() const;  // thread-safe
  // The log route of the component this loop runs (a process hosting several: ADR 0010): run() logs
  // through it, and so does a DDS thread that logs for one of its readers. Set before run().
  void set_log_route(const LogRoute* route) { log_route_ = route; }
  [[nodiscard]] const LogRoute* log_route() const { return log_route_; }

 private:
  struct Timer {
    TimerId id;
    double period;  // 0 = one shot
    Task fn;
  };
  const Clock& clock_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Task> tasks_;
  std::multimap<double, Timer> timers_;
  TimerId next_id_ = 1;
  bool stopped_ = false;
  Lateness lateness_;
  const LogRoute* log_route_ = nullptr;
};

}  // namespace cf
