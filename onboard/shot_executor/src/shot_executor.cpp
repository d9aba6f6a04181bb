#include "cf/shot_executor/shot_executor.hpp"

#include <algorithm>

namespace cf::executor {

ExecutorReport ShotExecutor::report(ActionState state, double start, double end, std::string reason) const {
  ExecutorReport r;
  r.command_seq = order_.seq;
  r.action_index = order_.action.index;
  r.state = state;
  r.start_time = start;
  r.end_time = end;
  r.reason = std::move(reason);
  return r;
}

void ShotExecutor::on_order(const ExecutorOrder& order, const Inputs& in, double now, ExecutorOutputs& out) {
  if (has_order_ && order.seq == order_.seq) return;  // the same order again (a durable topic replays it)
  has_order_ = true;
  // Starting the shot that is already holding its start pose keeps its controllers' state.
  if (order.kind == ExecutorOrderKind::StartShot && shot_ != nullptr && !finished_ &&
      order_.action.index == order.action.index && order_.kind == ExecutorOrderKind::PrepareShot) {
    order_ = order;
    shot_->schedule(order.start_time);
    start_reported_ = false;
    return;
  }
  if (current_ && !finished_) {
    current_->stop(in, now, out);
    out.report = report(ActionState::Cancelled, current_->started_at(), now, "replaced by a new order");
  }
  current_.reset();
  shot_ = nullptr;
  order_ = order;
  finished_ = false;
  start_reported_ = false;
  last_step_ = now;
  if (order.kind == ExecutorOrderKind::Stop) {
    out.vehicle = VehicleRequest{VehicleRequest::Kind::Hold};
    return;
  }
  current_ = make_behaviour(order, s_);
  if (!current_) {
    finished_ = true;
    out.report = report(ActionState::Failed, -1, now, "the executor cannot run this action");
    return;
  }
  if (order.kind != ExecutorOrderKind::Navigate) shot_ = static_cast<ShootingBehaviour*>(current_.get());
  current_->activate(in, now, out);
  if (order.kind == ExecutorOrderKind::Navigate) {
    start_reported_ = true;
    out.report = report(ActionState::Running, now, -1);
  }
}

void ShotExecutor::step(const Inputs& in, double now, ExecutorOutputs& out) {
  run_behaviour(in, now, out);
  avoid(in, out);
}

void ShotExecutor::avoid(const Inputs& in, ExecutorOutputs& out) {
  const bool running = current_ && !finished_;
  out.role = running ? current_->role() : AvoidanceRole::Idle;
  if (!out.preferred_velocity) out.preferred_velocity = out.velocity ? out.velocity->velocity : Vec3::Zero();
  const bool may_avoid = in.vehicle.flight_state == FlightState::FlyingAuto && (!running || current_->avoidable());
  if (in.avoidance != nullptr && may_avoid) {
    if (!avoiding_) out.notes.push_back("avoiding " + in.avoidance->other + ": the avoidance velocity comes first");
    avoiding_ = true;
    // The camera keeps filming: the behaviour's yaw rate and gimbal rates stay.
    const double yaw_rate = out.velocity ? out.velocity->yaw_rate : 0.0;
    out.velocity = VelocityCommand{in.avoidance->velocity, yaw_rate, std::nullopt};
    if (out.vehicle &&
        (out.vehicle->kind == VehicleRequest::Kind::GoTo || out.vehicle->kind == VehicleRequest::Kind::Hold))
      out.vehicle.reset();
    return;
  }
  if (!avoiding_) return;
  avoiding_ = false;
  out.notes.emplace_back("conflict over: back to the action");
  if (running) {
    current_->resume(in, out);
  } else if (in.vehicle.flight_state == FlightState::FlyingAuto) {
    out.vehicle = VehicleRequest{VehicleRequest::Kind::Hold};
  }
}

void ShotExecutor::run_behaviour(const Inputs& in, double now, ExecutorOutputs& out) {
  if (!current_ || finished_) return;
  const double dt = std::clamp(now - last_step_, 1e-3, 0.1);
  last_step_ = now;
  const BehaviourResult r = current_->run(in, now, dt, out);
  if (!start_reported_ && current_->started_at() >= 0.0) {
    start_reported_ = true;
    out.report = report(ActionState::Running, current_->started_at(), -1);
  }
  if (r.progress == Progress::Running) return;
  finished_ = true;
  current_->stop(in, now, out);
  if (shot_ != nullptr && r.progress == Progress::Done) out.vehicle = VehicleRequest{VehicleRequest::Kind::Hold};
  out.report = report(r.progress == Progress::Done ? ActionState::Done : ActionState::Failed, current_->started_at(),
                      now, r.reason);
  out.report->non_finite = r.non_finite;
}

}  // namespace cf::executor
