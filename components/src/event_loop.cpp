#include "cf/components/event_loop.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace cf {

void LoopThread::run() {
  std::unique_lock lock(mutex_);
  const auto running = [this] {
    return std::any_of(loops_.begin(), loops_.end(), [](const EventLoop* l) { return !l->stopped_; });
  };
  bool awake = false;
  while (running()) {
    bool ran = false;
    // By index: run_ready releases the lock while a task runs, and another thread may add a loop then.
    for (std::size_t i = 0; i < loops_.size(); ++i) ran = loops_[i]->run_ready(lock, awake) || ran;
    awake = ran;
    if (ran) continue;
    std::optional<Clock::WallTime> wake;
    for (const EventLoop* l : loops_) {
      const auto due = l->next_due();
      if (!due) continue;
      const Clock::WallTime at = l->clock_.wall_at(*due);
      if (!wake || at < *wake) wake = at;
    }
    waiting_ = true;
    waking_at_ = wake;
    if (wake) {
      cv_.wait_until(lock, *wake);
    } else {
      cv_.wait(lock);
    }
    waiting_ = false;
  }
}

std::size_t LoopThread::loops() const {
  std::lock_guard lock(mutex_);
  return loops_.size();
}

EventLoop::EventLoop(const Clock& clock)
    : clock_(clock), own_thread_(std::make_unique<LoopThread>()), thread_(*own_thread_) {
  thread_.loops_.push_back(this);
}

EventLoop::EventLoop(const Clock& clock, LoopThread& thread) : clock_(clock), thread_(thread) {
  std::lock_guard lock(thread_.mutex_);
  thread_.loops_.push_back(this);
}

EventLoop::~EventLoop() {
  std::lock_guard lock(thread_.mutex_);
  auto& loops = thread_.loops_;
  loops.erase(std::remove(loops.begin(), loops.end(), this), loops.end());
}

void EventLoop::post(Task task) {
  {
    std::lock_guard lock(thread_.mutex_);
    if (stopped_) return;
    tasks_.push_back(std::move(task));
    ++urgent_;
  }
  thread_.cv_.notify_one();
}

void EventLoop::post_within(double within, Task task) {
  bool wake = false;
  {
    std::lock_guard lock(thread_.mutex_);
    if (stopped_) return;
    tasks_.push_back(std::move(task));
    const double due = clock_.now() + within;
    if (!tasks_due_ || due < *tasks_due_) tasks_due_ = due;
    // Only when the thread sleeps past it, to wait less (a thread that is not waiting looks at the
    // deadline before it waits).
    wake = thread_.waiting_ && (!thread_.waking_at_ || clock_.wall_at(*tasks_due_) < *thread_.waking_at_);
  }
  if (wake) thread_.cv_.notify_one();
}

EventLoop::TimerId EventLoop::every(double period, Task fn) {
  std::lock_guard lock(thread_.mutex_);
  const TimerId id = next_id_++;
  // On the grid of its period in mission time: timers of one rate fire together (and those of rates
  // that divide each other at common instants), so a thread running several loops wakes once for them.
  const double first = period * (std::floor(clock_.now() / period) + 1.0);
  timers_.emplace(first, Timer{id, period, std::move(fn)});
  thread_.cv_.notify_one();
  return id;
}

EventLoop::TimerId EventLoop::at(double mission_time, Task fn) {
  std::lock_guard lock(thread_.mutex_);
  const TimerId id = next_id_++;
  timers_.emplace(mission_time, Timer{id, 0.0, std::move(fn)});
  thread_.cv_.notify_one();
  return id;
}

void EventLoop::cancel(TimerId id) {
  std::lock_guard lock(thread_.mutex_);
  for (auto it = timers_.begin(); it != timers_.end(); ++it) {
    if (it->second.id == id) {
      timers_.erase(it);
      return;
    }
  }
}

void EventLoop::run() {
  thread_.run();
}

std::optional<double> EventLoop::next_due() const {
  if (stopped_) return std::nullopt;
  std::optional<double> due = tasks_due_;
  if (!timers_.empty() && (!due || timers_.begin()->first < *due)) due = timers_.begin()->first;
  return due;
}

bool EventLoop::run_ready(std::unique_lock<std::mutex>& lock, bool awake) {
  if (stopped_) return false;
  const double now = clock_.now();
  const bool timer_due = !timers_.empty() && now >= timers_.begin()->first;
  // Tasks posted within a deadline run when the thread is up anyway, before a timer that reads them.
  if (urgent_ > 0 || (!tasks_.empty() && (awake || timer_due || now >= *tasks_due_))) {
    std::vector<Task> batch;
    batch.swap(tasks_);
    urgent_ = 0;
    tasks_due_.reset();
    lock.unlock();
    {
      const ScopedLogRoute route(log_route_);
      for (auto& t : batch) t();
    }
    lock.lock();
    return true;
  }
  if (!timer_due) return false;
  const double due = timers_.begin()->first;
  auto node = timers_.extract(timers_.begin());
  Timer timer = std::move(node.mapped());
  if (timer.period > 0) {
    ++lateness_.periodic_ticks;
    if (now - due > timer.period) ++lateness_.late_ticks;
    if (now - due > lateness_.worst) {
      lateness_.worst = now - due;
      lateness_.worst_at = now;
    }
    // Keep the phase; when late by more than a period, skip the missed slots instead of firing a burst
    // (or a second tick at once).
    double next = due + timer.period * (std::floor((now - due) / timer.period) + 1.0);
    if (next <= now) next += timer.period;  // floor's rounding at an exact multiple
    timers_.emplace(next, Timer{timer.id, timer.period, timer.fn});
  }
  lock.unlock();
  {
    const ScopedLogRoute route(log_route_);
    timer.fn();
  }
  lock.lock();
  return true;
}

EventLoop::Lateness EventLoop::lateness() const {
  std::lock_guard lock(thread_.mutex_);
  return lateness_;
}

void EventLoop::stop() {
  {
    std::lock_guard lock(thread_.mutex_);
    stopped_ = true;
  }
  thread_.cv_.notify_all();
}

}  // namespace cf
