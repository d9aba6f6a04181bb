#include "mission_controller_component.hpp"

#include <filesystem>
#include <fstream>

#include "cf/components/convert.hpp"
#include "cf/mission_controller/planner_config.hpp"

namespace cf::mission_controller {

Status MissionControllerComponent::configure() {
  ConfigReader r(ctx_.config);
  ControllerSettings s;
  s.schedule_events = r.get<bool>("mission_controller.schedule_events");
  s.event_lead = ctx_.clock.rate() * r.get<double>("mission_controller.event_lead");  // the link's delay is wall time
  s.scheduled_event_lead = ctx_.clock.rate() * r.get<double>("mission_controller.scheduled_event_lead");
  // Wall-clock seconds: a stack's silence does not speed up with a simulation run at K times real time.
  s.drone_timeout = ctx_.clock.rate() * r.get<double>("mission_controller.drone_timeout");
  auto planner = planner_settings(r);
  if (auto st = r.status(); !st) return st;
  // How long before each event its drones hear of it: a shot on it may run up that long.
  for (const auto& e : mission_.events) {
    planner.event_lead[e.id] = e.automatic ? 0.0 : s.schedule_events ? std::max(s.event_lead, s.scheduled_event_lead)
                                                                     : s.event_lead;
  }
  s.planner = planner;
  auto plan = planner::plan_mission(mission_, planner);
  if (!plan) return plan.error();
  for (const auto& w : plan->warnings) spdlog::warn("planner: {}", w);
  for (const auto& u : plan->uncovered) spdlog::warn("planner: shot {} not covered: {}", u.shot_id, u.reason);
  if (!plan->optimal) spdlog::info("planner: search stopped at planner.search_nodes: the best plan found is flown");
  for (const auto& [shot, drone] : plan->shot_drone) spdlog::info("planner: {} -> {}", shot, drone);
  controller_ = std::make_unique<MissionController>(mission_, *plan, s);

  auto& p = ctx_.participant;
  auto& loop = ctx_.loop;
  auto run = [this](auto&& fn) {
    ControllerOutputs out;
    fn(out);
    publish(out);
  };
  event_request_in_ = std::make_unique<Reader<msg::EventRequest>>(
      p, topics::event_request, loop, [this, run](const msg::EventRequest& m) {
        run([&](ControllerOutputs& out) {
          controller_->request_event({m.event_id(), m.time(), convert::from_msg(m.source())}, m.requester(),
                                     ctx_.clock.now(), out);
        });
      });
  mission_edit_in_ =
      std::make_unique<Reader<msg::MissionEdit>>(p, topics::mission_edit, loop, [this, run](const msg::MissionEdit& m) {
        if (m.mission_id() != mission_.id) return;
        run([&](ControllerOutputs& out) {
          const bool drone = m.kind() == msg::EDIT_TAKE_OUT_DRONE;
          const std::string refused = drone ? controller_->take_out_drone(m.id(), m.requester(), ctx_.clock.now(), out)
                                            : controller_->take_out_shot(m.id(), m.requester(), ctx_.clock.now(), out);
          if (refused.empty()) {
            spdlog::info("{} took {} {} out", m.requester(), drone ? "drone" : "shot", m.id());
          } else {
            out.notices.push_back("not taken out (" + m.requester() + "): " + refused);
          }
          out.status_changed = true;
        });
      });
  scheduler_status_in_ = std::make_unique<Reader<msg::SchedulerStatus>>(
      p, topics::scheduler_status.on_any_vehicle(), loop,
      [this, run](const msg::SchedulerStatus& m) {
        run([&](ControllerOutputs& out) {
          controller_->on_scheduler_status(convert::from_msg(m), ctx_.clock.now(), out);
        });
      },
      [](const msg::SchedulerStatus& m) { return convert::check(m); });
  flown_plan_in_ = std::make_unique<Reader<msg::Plan>>(
      p, topics::flown_plan.on_any_vehicle(), loop,
      [this](const msg::Plan& m) { controller_->on_flown_plan(convert::from_msg(m), ctx_.clock.now()); },
      [](const msg::Plan& m) { return convert::check(m); });
  action_status_in_ = std::make_unique<Reader<msg::ActionStatus>>(
      p, topics::action_status.on_any_vehicle(), loop, [this, run](const msg::ActionStatus& m) {
        const ActionReport a = convert::from_msg(m);
        run([&](ControllerOutputs& out) { controller_->on_action_status(a, ctx_.clock.now(), out); });
      });
  fleet_state_in_ = std::make_unique<Reader<msg::DroneState>>(
      p, topics::fleet_state.on_any_vehicle(), loop,
      [this](const msg::DroneState& m) { controller_->on_drone_state(convert::from_msg(m), ctx_.clock.now()); },
      [](const msg::DroneState& m) { return convert::check(m); });
  const auto on_alarm = [this, run](const msg::Alarm& m) {
    run([&](ControllerOutputs& out) { controller_->on_alarm(convert::from_msg(m), ctx_.clock.now(), out); });
  };
  const auto check_alarm = [](const msg::Alarm& m) { return convert::check(m); };
  alarm_in_ = std::make_unique<Reader<msg::Alarm>>(p, topics::alarm.on_any_vehicle(), loop, on_alarm, check_alarm);
  ground_alarm_in_ = std::make_unique<Reader<msg::Alarm>>(p, topics::ground_alarm, loop, on_alarm, check_alarm);
  conflict_warning_in_ = std::make_unique<Reader<msg::ConflictWarning>>(
      p, topics::conflict_warning.on_any_vehicle(), loop,
      [this](const msg::ConflictWarning& w) {
        conflicts_.on_warning(w.drone_id(), w.other_drone(), w.active(), w.enforced(), w.distance(), w.stamp());
      },
      [](const msg::ConflictWarning& w) { return convert::check(w); });
  gimbal_override_in_ = std::make_unique<Reader<msg::GimbalOverride>>(
      p, topics::gimbal_override, loop,
      [this](const msg::GimbalOverride& o) {
        // In the log file and the published document with the next status (its period bounds the delay).
        if (mission_.drone(o.drone_id()) != nullptr) hands_.on_sample(o.drone_id(), o.taken(), o.who(), o.stamp());
      },
      [](const msg::GimbalOverride& o) { return convert::check(o); });
  vehicle_profile_in_ = std::make_unique<Reader<msg::VehicleProfile>>(
      p, topics::vehicle_profile.on_any_vehicle(), loop,
      [this](const msg::VehicleProfile& m) {
        if (mission_.drone(m.drone_id()) == nullptr || started_) return;
        auto t = convert::from_msg(m);
        t.source = m.autopilot() + " (" + m.source() + ")";
        vehicle_timing_[m.drone_id()] = t;
        start_when_timed();
      },
      [](const msg::VehicleProfile& m) { return convert::check(m); });
  plan_out_ = std::make_unique<Writer<msg::Plan>>(p, topics::plan);
  event_out_ = std::make_unique<Writer<msg::Event>>(p, topics::event);
  mission_status_out_ = std::make_unique<Writer<msg::MissionStatus>>(p, topics::mission_status);
  mission_log_out_ = std::make_unique<Writer<msg::MissionLog>>(p, topics::mission_log);
  for (const Status& st :
       {event_request_in_->status(), mission_edit_in_->status(), scheduler_status_in_->status(),
        flown_plan_in_->status(), action_status_in_->status(), fleet_state_in_->status(), alarm_in_->status(),
        ground_alarm_in_->status(), conflict_warning_in_->status(), gimbal_override_in_->status(),
        vehicle_profile_in_->status(), plan_out_->status(),
        event_out_->status(), mission_status_out_->status(), mission_log_out_->status()}) {
    if (!st) return st;
  }
  return {};
}

Status MissionControllerComponent::activate() {
  ConfigReader r(ctx_.config);
  const double status_period = r.get<double>("mission_controller.status_period");
  const double tick = 1.0 / r.get<double>("mission_controller.tick_rate");
  const double adopt_window = ctx_.clock.rate() * r.get<double>("mission_controller.adopt_window");
  const double takeover_after = ctx_.clock.rate() * r.get<double>("mission_controller.takeover_after");
  timing_deadline_ = ctx_.clock.rate() * r.get<double>("mission_controller.vehicle_timing_wait");
  if (auto st = r.status(); !st) return st;
  const double now = ctx_.clock.now();
  // Up late on a loaded machine is not a restart: the plans go out now (a scheduler that has them already
  // takes the same revision as a copy).
  if (now < takeover_after) {
    // Plans go out at mission time 0, when every process of the run shares the clock, made with each
    // drone's vehicle timing (or as soon after as every drone has said it).
    ctx_.loop.at(0.0, [this] { start_when_timed(); });
  } else {
    started_ = true;
    // Started mid-mission (the ground station restarted): the drones may be flying plans already.
    spdlog::warn("started at t={:.1f} s, after the mission began: listening to the drones (at most {:.1f} s) first",
                 now, adopt_window);
    controller_->begin_recovery(now, adopt_window);
  }
  ctx_.loop.every(tick, [this] {
    if (!started_) {
      start_when_timed();
      return;
    }
    ControllerOutputs out;
    controller_->tick(ctx_.clock.now(), out);
    publish(out);
  });
  ctx_.loop.every(status_period, [this] { publish_status(); });
  return {};
}

void MissionControllerComponent::start_when_timed() {
  const double now = ctx_.clock.now();
  if (started_ || now < 0.0) return;
  std::vector<std::string> silent;
  for (const auto& d : mission_.drones) {
    if (vehicle_timing_.count(d.id) == 0) silent.push_back(d.id);
  }
  if (!silent.empty() && now < timing_deadline_) return;
  started_ = true;
  for (const auto& d : silent) {
    spdlog::warn("{} did not say how long its vehicle takes (cinefleet/vehicle_profile): planned with the planner's "
                 "figures",
                 d);
  }
  plan_with_vehicle_timing();
  ControllerOutputs out;
  controller_->start(now, out);
  publish(out);
}

void MissionControllerComponent::plan_with_vehicle_timing() {
  planner::PlannerSettings s = controller_->planner_settings();
  s.drone_timing = vehicle_timing_;
  for (const auto& [drone, t] : vehicle_timing_) {
    spdlog::info("{}: take-off {:.1f} s, landing {:.1f} s from {:.0f} m ({})", drone,
                 takeoff_time(t, s.takeoff_altitude), landing_time(t, s.takeoff_altitude), s.takeoff_altitude,
                 t.source);
  }
  if (vehicle_timing_.empty()) return;
  auto plan = planner::plan_mission(mission_, s);
  if (!plan) {
    spdlog::error("planner: with the drones' own timing, {}: flying the plan made with the planner's figures",
                  plan.error().message);
    return;
  }
  for (const auto& w : plan->warnings) spdlog::warn("planner (the drones' timing): {}", w);
  for (const auto& u : plan->uncovered) spdlog::warn("planner: shot {} not covered: {}", u.shot_id, u.reason);
  controller_->use_plan(std::move(*plan), s);
}

void MissionControllerComponent::deactivate() {
  publish_status();
  write_log();
}

void MissionControllerComponent::publish(const ControllerOutputs& out) {
  for (const auto& plan : out.plans) {
    spdlog::info("plan revision {} for {}: {} actions", plan.revision, plan.drone_id, plan.actions.size());
    plan_out_->write(convert::to_msg(plan));
  }
  for (const auto& e : out.events) {
    msg::Event m;
    m.event_id(e.id);
    m.mission_id(mission_.id);
    m.time(e.time);
    m.source(convert::to_msg(e.source));
    spdlog::info("event {} raised at t={:.3f}", e.id, e.time);
    event_out_->write(m);
  }
  for (const auto& n : out.notices) spdlog::warn("{}", n);
  if (out.status_changed) {
    publish_status();
    write_log();
  }
}

void MissionControllerComponent::publish_status() {
  msg::MissionStatus s;
  s.mission_id(mission_.id);
  s.state(static_cast<msg::MissionState>(static_cast<int>(controller_->state())));
  s.stamp(ctx_.clock.now());
  s.message(controller_->message());
  for (const auto& [id, d] : controller_->drones()) {
    msg::DroneSummary ds;
    ds.drone_id(id);
    ds.scheduler(convert::to_msg(d.scheduler));
    ds.actions_done(static_cast<uint32_t>(controller_->actions_done(id)));
    ds.actions_total(static_cast<uint32_t>(controller_->actions_total(id)));
    ds.landed(d.landed());
    s.drones().push_back(ds);
  }
  mission_status_out_->write(s);
  publish_log();
}

// Published with the status, when it changed: a conflict's distances change it without a status change,
// so the status period bounds how old the recorded document can be.
void MissionControllerComponent::publish_log() {
  std::string document = log_document().dump();
  if (document == published_log_) return;
  msg::MissionLog m;
  m.mission_id(mission_.id);
  m.revision(++log_revision_);
  m.stamp(ctx_.clock.now());
  m.document(document);
  mission_log_out_->write(m);
  published_log_ = std::move(document);
}

nlohmann::json MissionControllerComponent::log_document() const {
  auto log = controller_->log();
  log["conflicts"] = conflicts_.to_json();
  log["vehicle_timing"] = nlohmann::json::object();
  const auto& planner = controller_->planner_settings();
  for (const auto& d : mission_.drones) {
    const VehicleTiming& t = planner.timing_of(d.id);
    log["vehicle_timing"][d.id] = {{"source", t.source},
                                   {"takeoff_s", takeoff_time(t, planner.takeoff_altitude)},
                                   {"landing_s", landing_time(t, planner.takeoff_altitude)},
                                   {"acceleration", t.acceleration}};
  }
  log["gimbal_by_hand"] = hands_.to_json();
  return log;
}

void MissionControllerComponent::write_log() const {
  if (log_file_.empty()) return;
  const std::string tmp = log_file_ + ".tmp";
  {
    std::ofstream out(tmp);
    out << log_document().dump(2) << "\n";
  }
  std::filesystem::rename(tmp, log_file_);
}

}  // namespace cf::mission_controller
