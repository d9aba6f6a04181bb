#pragma once
// The single thread on which a component's logic runs: DDS callbacks post samples here, timers fire here
// on the mission clock. Component logic therefore needs no locks.
//
// Several components hosted in one process may run their loops on one LoopThread (ADR 0010): each loop
// keeps its own tasks, timers, lateness and log route; the thread runs whichever has work. A sample one
// of them writes to another is then delivered without waking a thread: on a 2-core machine hosting 20
// drone stacks the thread switches, not the work, were most of a stack's CPU.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "cf/common/clock.hpp"
#include "cf/common/log.hpp"

namespace cf {

class EventLoop;

// The thread one or more event loops run on: run() returns once every loop on it has stopped.
class LoopThread {
 public:
  LoopThread() = default;
  LoopThread(const LoopThread&) = delete;
  LoopThread& operator=(const LoopThread&) = delete;
  void run();
  [[nodiscard]] std::size_t loops() const;  // thread-safe

 private:
  friend class EventLoop;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<EventLoop*> loops_;
  bool waiting_ = false;
  std::optional<Clock::WallTime> waking_at_;  // while it waits: when it wakes (none: when notified)
};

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

  // A loop with a thread of its own: run() runs it.
  explicit EventLoop(const Clock& clock);
  // A loop on `thread`, beside others: thread.run() (or run() of any of them) runs them all. The thread
  // must outlive the loop.
  EventLoop(const Clock& clock, LoopThread& thread);
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;
  ~EventLoop();

  // Thread-safe. Ignored once the loop has stopped.
  void post(Task task);
  // Thread-safe: runs the task within `within` mission seconds, when its thread wakes anyway (a timer of
  // any loop on it) or at that deadline, without waking the thread for it. For samples a component only
  // reads at its own ticks: each would otherwise be a thread switch (ADR 0010).
  void post_within(double within, Task task);
  // Calls fn every `period` mission seconds, at the multiples of `period` (first the next one).
  TimerId every(double period, Task fn);
  // Calls fn once when the mission clock reaches `mission_time` (at once if it has passed).
  TimerId at(double mission_time, Task fn);
  void cancel(TimerId id);

  void run();   // runs this loop's thread; returns once it (and every loop sharing its thread) stopped
  void stop();  // thread-safe
  [[nodiscard]] const Clock& clock() const { return clock_; }
  [[nodiscard]] double now() const { return clock_.now(); }
  [[nodiscard]] Lateness lateness() const;  // thread-safe
  // The log route of the component this loop runs (a process hosting several: ADR 0010): its tasks and
  // timers log through it, and so does a DDS thread that logs for one of its readers. Set before run().
  void set_log_route(const LogRoute* route) { log_route_ = route; }
  [[nodiscard]] const LogRoute* log_route() const { return log_route_; }

 private:
  friend class LoopThread;
  struct Timer {
    TimerId id;
    double period;  // 0 = one shot
    Task fn;
  };
  // Under the thread's mutex (released while a task or timer runs): this loop's posted tasks, then one
  // due timer. False when it had nothing to do. `awake`: the thread ran something since it last waited,
  // so tasks posted within a deadline run now too.
  bool run_ready(std::unique_lock<std::mutex>& lock, bool awake);
  // Under the thread's mutex: the mission time its thread must wake by for it (its next timer or the
  // deadline of a post_within task), none when stopped or idle.
  [[nodiscard]] std::optional<double> next_due() const;
  const Clock& clock_;
  std::unique_ptr<LoopThread> own_thread_;
  LoopThread& thread_;
  std::vector<Task> tasks_;
  std::size_t urgent_ = 0;           // of tasks_, those posted to run at once
  std::optional<double> tasks_due_;  // mission time the earliest post_within task must run by
  std::multimap<double, Timer> timers_;
  TimerId next_id_ = 1;
  bool stopped_ = false;
  Lateness lateness_;
  const LogRoute* log_route_ = nullptr;
};

}  // namespace cf
