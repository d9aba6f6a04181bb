#include "cf/components/event_loop.hpp"

#include <algorithm>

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
          // Keep the phase; when late by more than a period, skip ahead instead of firing a burst.
          const double next = std::max(due + timer.period, clock_.now());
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

void EventLoop::stop() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
  }
  cv_.notify_all();
}

}  // namespace cf
