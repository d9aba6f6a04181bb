#pragma once
// The shot executor's logic: runs the behaviour the scheduler orders (navigation or shot), steps it at
// the control rate, and reports when it really started and how it ended.
#include <memory>

#include "cf/shot_executor/behaviours.hpp"

namespace cf::executor {

class ShotExecutor {
 public:
  explicit ShotExecutor(const ExecutorSettings& settings) : s_(settings) {}
  void on_order(const ExecutorOrder& order, const Inputs& in, double now, ExecutorOutputs& out);
  void step(const Inputs& in, double now, ExecutorOutputs& out);
  [[nodiscard]] bool busy() const { return current_ != nullptr && !finished_; }
  [[nodiscard]] const ExecutorOrder& order() const { return order_; }
  [[nodiscard]] bool avoiding() const { return avoiding_; }

 private:
  ExecutorReport report(ActionState state, double start, double end, std::string reason = {}) const;
  void run_behaviour(const Inputs& in, double now, ExecutorOutputs& out);
  // Collision avoidance over the behaviour's outputs: its velocity replaces theirs while it lasts.
  void avoid(const Inputs& in, ExecutorOutputs& out);
  ExecutorSettings s_;
  std::unique_ptr<Behaviour> current_;
  ShootingBehaviour* shot_ = nullptr;  // current_ when it is a shot
  ExecutorOrder order_;
  bool has_order_ = false;
  double last_step_ = -1.0;
  bool finished_ = false;
  bool start_reported_ = false;
  bool avoiding_ = false;
};

}  // namespace cf::executor
