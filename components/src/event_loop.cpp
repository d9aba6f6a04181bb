#include "cf/components/event_loop.hpp"

#include <algorithm>
#include <cmath>

namespace cf {

void EventLoop::post(Task task) {
  {
    std::lock_guard lock(mutex_);
    if (stopped_) return;
    tasks_.push_back(std::move(task));
  }
  cv_.notify_one();
}

EventLoop::TimerId EventLoop::every(double period, Task fn) {
  std::lock_guard lock(mutex_);
  const TimerId id = next_id_++;
  timers_.emplace(clock_.now() + period, Timer{id, period, std::move(fn)});
  cv_.notify_one();
  return id;
}

EventLoop::TimerId EventLoop::at(double mission_time, Task fn) {
  std::lock_guard lock(mutex_);
  const TimerId id = next_id_++;
  timers_.emplace(mission_time, Timer{id, 0.0, std::move(fn)});
  cv_.notify_one();
  return id;
}

void EventLoop::cancel(TimerId id) {
  std::lock_guard lock(mutex_);
  for (auto it = timers_.begin(); it != timers_.end(); ++it) {
    if (it->second.id == id) {
      timers_.erase(it);
      return;
    }
  }
}

void EventLoop::run() {
  const ScopedLogRoute route(log_route_);
  std::unique_lock lock(mutex_);
  while (!stopped_) {
    if (!tasks_.empty()) {
      std::vector<Task> batch;
      batch.swap(tasks_);
      lock.unlock();
      for (auto& t : batch) t();
      lock.lock();
      continue;
    }
    if (!timers_.empty()) {
      const double due = timers_.begin()->first;
      if (clock_.now() >= due) {
        auto node = timers_.extract(timers_.begin());
        Timer timer = std::move(node.mapped());
        if (timer.period > 0) {
          const double now = clock_.now();
          ++lateness_.periodic_ticks;
          if (now - due > timer.period) ++lateness_.late_ticks;
          if (now - due > lateness_.worst) {
            lateness_.worst = now - due;
            lateness_.worst_at = now;
          }
          // Keep the phase; when late by more than a period, skip the missed slots instead of firing a
          // burst (or a second tick at once).
          double next = due + timer.period * (std::floor((now - due) / timer.period) + 1.0);
          if (next <= now) next += timer.period;  // floor's rounding at an exact multiple
          timers_.emplace(next, Timer{timer.id, timer.period, timer.fn});
        }
        lock.unlock();
        timer.fn();
        lock.lock();
        continue;
      }
      cv_.wait_until(lock, clock_.wall_at(due));
    } else {
      cv_.wait(lock);
    }
  }
}

EventLoop::Lateness EventLoop::lateness() const {
  std::lock_guard lock(mutex_);
  return lateness_;
}

void EventLoop::stop() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
  }
  cv_.notify_all();
}

}  // namespace cf
