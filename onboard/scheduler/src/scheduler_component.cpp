#include "scheduler_component.hpp"

#include "cf/components/convert.hpp"

namespace cf::scheduler {

Status SchedulerComponent::configure() {
  ConfigReader r(ctx_.config);
  SchedulerSettings s;
  mission_id_ = r.get<std::string>("scheduler.mission_id");
  s.min_battery = r.get<double>("scheduler.min_battery");
  s.state_timeout = r.get<double>("scheduler.state_timeout");
  auto& c = s.contingency;
  c.low_battery = r.get<double>("scheduler.contingency.low_battery");
  c.gps_loss_timeout = r.get<double>("scheduler.contingency.gps_loss_timeout");
  const double rate = ctx_.clock.rate();  // wall seconds to mission seconds
  c.link_timeout = rate * r.get<double>("scheduler.contingency.link_timeout");
  c.link_land_after = rate * r.get<double>("scheduler.contingency.link_land_after");
  const auto policy = parse_link_loss_policy(r.get<std::string>("scheduler.contingency.link_policy"));
  if (auto st = r.status(); !st) return st;
  if (!policy) return make_error("scheduler.contingency.link_policy: " + policy.error().message);
  c.link_policy = *policy;
  const auto restart = parse_restart_policy(r.get<std::string>("scheduler.restart_policy"));
  s.plan_wait = rate * r.get<double>("scheduler.plan_wait");
  if (auto st = r.status(); !st) return st;
  if (!restart) return make_error("scheduler.restart_policy: " + restart.error().message);
  s.restart_policy = *restart;
  scheduler_ = std::make_unique<Scheduler>(drone_id_, s, ctx_.clock.now());

  auto& p = ctx_.participant;
  auto& loop = ctx_.loop;
  auto run = [this](auto&& fn) {
    SchedulerOutputs out;
    fn(out);
    publish(out);
  };
  plan_in_ = std::make_unique<Reader<msg::Plan>>(
      p, topics::plan, loop,
      [this, run](const msg::Plan& m) {
        if (m.drone_id() != drone_id_ || (!mission_id_.empty() && m.mission_id() != mission_id_)) return;
        const DronePlan plan = convert::from_msg(m);
        origin_ = plan.origin;
        if (mission_id_.empty()) mission_id_ = plan.mission_id;  // from now on, events of this mission only
        spdlog::info("plan revision {} with {} actions", plan.revision, plan.actions.size());
        run([&](SchedulerOutputs& out) { scheduler_->on_plan(plan, ctx_.clock.now(), out); });
      },
      [](const msg::Plan& m) { return convert::check(m); });
  event_in_ = std::make_unique<Reader<msg::Event>>(
      p, topics::event, loop,
      [this, run](const msg::Event& e) {
        if (!mission_id_.empty() && e.mission_id() != mission_id_) return;
        const double now = ctx_.clock.now();
        if (const auto first = scheduler_->event_time(e.event_id())) {
          spdlog::warn("event {} again (t={:.3f}, received at {:.3f}): ignored, it happened at t={:.3f} (#{})",
                       e.event_id(), e.time(), now, *first, ++duplicate_events_);
          return;
        }
        spdlog::info("event {} at t={:.3f} (received at {:.3f})", e.event_id(), e.time(), now);
        run([&](SchedulerOutputs& out) {
          scheduler_->on_event({e.event_id(), e.time(), convert::from_msg(e.source())}, now, out);
        });
      },
      [](const msg::Event& e) { return convert::check(e); });
  executor_status_in_ = std::make_unique<Reader<msg::ExecutorStatus>>(
      p, topics::executor_status.on(drone_id_), loop, [this, run](const msg::ExecutorStatus& m) {
        if (m.drone_id() != drone_id_) return;
        run([&](SchedulerOutputs& out) {
          scheduler_->on_executor_report(convert::from_msg(m), ctx_.clock.now(), out);
        });
      });
  vehicle_state_in_ = std::make_unique<Reader<msg::DroneState>>(
      p, topics::vehicle_state.on(drone_id_), loop,
      [this](const msg::DroneState& m) {
        if (m.drone_id() == drone_id_) scheduler_->on_vehicle_state(convert::from_msg(m), ctx_.clock.now());
      },
      [](const msg::DroneState& m) { return convert::check(m); });
  mission_status_in_ = std::make_unique<Reader<msg::MissionStatus>>(
      p, topics::mission_status, loop, [this](const msg::MissionStatus& m) {
        if (mission_id_.empty() || m.mission_id() == mission_id_) scheduler_->on_ground_contact(ctx_.clock.now());
      });
  alarm_in_ = std::make_unique<Reader<msg::Alarm>>(
      p, topics::ground_alarm, loop,
      [this, run](const msg::Alarm& m) {
        if (m.source() != kGroundSource) return;
        spdlog::warn("alarm from the ground ({}): {}", m.target_drone().empty() ? "all drones" : m.target_drone(),
                     m.message());
        run([&](SchedulerOutputs& out) { scheduler_->on_alarm(convert::from_msg(m), ctx_.clock.now(), out); });
      },
      [](const msg::Alarm& m) { return convert::check(m); });
  executor_command_out_ = std::make_unique<Writer<msg::ExecutorCommand>>(p, topics::executor_command.on(drone_id_));
  alarm_out_ = std::make_unique<Writer<msg::Alarm>>(p, topics::alarm.on(drone_id_));
  action_status_out_ = std::make_unique<Writer<msg::ActionStatus>>(p, topics::action_status.on(drone_id_));
  scheduler_status_out_ = std::make_unique<Writer<msg::SchedulerStatus>>(p, topics::scheduler_status.on(drone_id_));
  flown_plan_out_ = std::make_unique<Writer<msg::Plan>>(p, topics::flown_plan.on(drone_id_));
  for (const Status& st :
       {plan_in_->status(), event_in_->status(), executor_status_in_->status(), vehicle_state_in_->status(),
        mission_status_in_->status(), alarm_in_->status(), executor_command_out_->status(), alarm_out_->status(),
        action_status_out_->status(), scheduler_status_out_->status(), flown_plan_out_->status()}) {
    if (!st) return st;
  }
  return {};
}

Status SchedulerComponent::activate() {
  ConfigReader r(ctx_.config);
  const double tick = 1.0 / r.get<double>("scheduler.tick_rate");
  const double status_period = r.get<double>("scheduler.status_period");
  if (auto st = r.status(); !st) return st;
  ctx_.loop.every(tick, [this] {
    SchedulerOutputs out;
    scheduler_->tick(ctx_.clock.now(), out);
    publish(out);
  });
  ctx_.loop.every(status_period, [this] { publish_status(); });
  publish_status();
  return {};
}

void SchedulerComponent::deactivate() {
  publish_status();
}

void SchedulerComponent::publish(const SchedulerOutputs& out) {
  const double now = ctx_.clock.now();
  for (const auto& o : out.orders) executor_command_out_->write(convert::to_msg(o, drone_id_, origin_));
  for (const auto& a : out.actions) action_status_out_->write(convert::to_msg(a, scheduler_->revision(), now));
  for (const auto& a : out.alarms) {
    spdlog::warn("contingency ({}): {}", to_string(a.kind), a.message);
    alarm_out_->write(convert::to_msg(a));
  }
  if (out.flown_changed) {
    DronePlan flown = scheduler_->flown_plan();
    flown.mission_id = mission_id_;
    flown.origin = origin_;
    flown_plan_out_->write(convert::to_msg(flown));
  }
  if (out.status_changed) {
    spdlog::info("scheduler {}{}{}", to_string(scheduler_->state()), scheduler_->reason().empty() ? "" : ": ",
                 scheduler_->reason());
    publish_status();
  }
}

void SchedulerComponent::publish_status() {
  scheduler_status_out_->write(convert::to_msg(scheduler_->report(), ctx_.clock.now()));
}

}  // namespace cf::scheduler
