#include "ual_component.hpp"

#include "cf/components/convert.hpp"
#include "mavlink_settings.hpp"
#include "timing_settings.hpp"

namespace cf::ual {

Status UalComponent::configure() {
  ConfigReader r(ctx_.config);
  VehicleSettings settings;
  const auto backend = r.get<std::string>("ual.backend");
  settings.watchdog_timeout = r.get<double>("ual.watchdog_timeout");
  settings.state_timeout = r.get<double>("ual.state_timeout");
  settings.min_takeoff_altitude = r.get<double>("ual.min_takeoff_altitude");
  fleet_period_ = 1.0 / r.get<double>("ual.fleet_state_rate");
  RadioImpairmentSettings radio;
  radio.loss = r.get<double>("ual.sim_radio.loss");
  radio.delay = r.get<double>("ual.sim_radio.delay");
  radio.jitter = r.get<double>("ual.sim_radio.jitter");
  if (auto st = r.status(); !st) return st;
  if (radio.loss < 0 || radio.loss > 1 || radio.delay < 0 || radio.jitter < 0 || radio.jitter > radio.delay)
    return make_error("ual.sim_radio: loss must be in [0, 1], delay >= jitter >= 0");
  radio_ = std::make_unique<RadioImpairment>(radio, drone_id_);
  if (radio_->active()) {
    spdlog::warn("simulated radio: fleet telemetry loses {:.0f} %, arrives {:.0f} +- {:.0f} ms late", radio.loss * 100,
                 radio.delay * 1000, radio.jitter * 1000);
  }
  if (backend == "simulator") {
    if (auto st = configure_simulator_backend(settings); !st) return st;
  } else if (backend == "mavlink") {
    if (auto st = configure_mavlink_backend(settings); !st) return st;
  } else {
    return make_error("ual.backend: unknown backend '" + backend + "' (available: simulator, mavlink)");
  }

  auto& p = ctx_.participant;
  auto& loop = ctx_.loop;
  const auto mine = [this](const std::string& id) { return id == drone_id_; };
  vehicle_command_in_ = std::make_unique<Reader<msg::VehicleCommand>>(
      p, topics::vehicle_command.on(drone_id_), loop,
      [this, mine](const msg::VehicleCommand& c) {
        if (mine(c.drone_id())) on_vehicle_command(c);
      },
      [](const auto& c) { return convert::check(c); });
  velocity_setpoint_in_ = std::make_unique<Reader<msg::VelocitySetpoint>>(
      p, topics::velocity_setpoint.on(drone_id_), loop,
      [this, mine](const msg::VelocitySetpoint& c) {
        if (!mine(c.drone_id())) return;
        std::optional<TrajectoryTarget> reference;
        if (c.has_reference()) {
          reference =
              TrajectoryTarget{convert::from_msg(c.reference().position()), convert::from_msg(c.reference().velocity()),
                               convert::from_msg(c.reference().acceleration())};
        }
        if (auto st = vehicle_->set_velocity(convert::from_msg(c.velocity()), c.yaw_rate(), ctx_.clock.now(),
                                             convert::from_msg(c.role()), reference);
            !st) {
          spdlog::debug("{}", st.error().message);
        }
      },
      [](const auto& c) { return convert::check(c); });
  vehicle_state_out_ = std::make_unique<Writer<msg::DroneState>>(p, topics::vehicle_state.on(drone_id_));
  fleet_state_out_ = std::make_unique<Writer<msg::DroneState>>(p, topics::fleet_state.on(drone_id_));
  vehicle_refusal_out_ = std::make_unique<Writer<msg::VehicleRefusal>>(p, topics::vehicle_refusal.on(drone_id_));
  alarm_out_ = std::make_unique<Writer<msg::Alarm>>(p, topics::alarm.on(drone_id_));
  vehicle_profile_out_ = std::make_unique<Writer<msg::VehicleProfile>>(p, topics::vehicle_profile.on(drone_id_));
  for (const Status& st : {vehicle_command_in_->status(), velocity_setpoint_in_->status(), vehicle_state_out_->status(),
                           fleet_state_out_->status(), vehicle_refusal_out_->status(), alarm_out_->status(),
                           vehicle_profile_out_->status()}) {
    if (!st) return st;
  }
  return {};
}

Status UalComponent::configure_simulator_backend(const VehicleSettings& settings) {
  auto timing = read_vehicle_timing(ctx_.config, "simulator");
  if (!timing) return timing.error();
  simulator_timing_ = *timing;
  vehicle_ = std::make_unique<SimBackendVehicle>(settings, *this);
  auto& p = ctx_.participant;
  autopilot_state_in_ = std::make_unique<Reader<msg::DroneState>>(
      p, topics::autopilot_state.on(drone_id_), ctx_.loop,
      [this](const msg::DroneState& s) {
        if (s.drone_id() == drone_id_) on_autopilot_state(s);
      },
      [](const auto& s) { return convert::check(s); });
  autopilot_command_out_ = std::make_unique<Writer<msg::VehicleCommand>>(p, topics::autopilot_command.on(drone_id_));
  autopilot_setpoint_out_ =
      std::make_unique<Writer<msg::VelocitySetpoint>>(p, topics::autopilot_setpoint.on(drone_id_));
  for (const Status& st :
       {autopilot_state_in_->status(), autopilot_command_out_->status(), autopilot_setpoint_out_->status()}) {
    if (!st) return st;
  }
  return {};
}

Status UalComponent::configure_mavlink_backend(const VehicleSettings& settings) {
  auto read = read_mavlink_settings(ctx_.config);
  if (!read) return read.error();
  const MavlinkBackendSettings& b = *read;
  signing_key_ = b.signing_key;
  fence_full_height_ = b.fence_full_height;
  const auto& url = b.url;
  const auto& m = b.vehicle;
  auto link = mavlink::open_link(url);
  if (!link) return make_error("ual.mavlink.url: " + link.error().message);
  mavlink_link_ = std::move(*link);
  mavlink_period_ = 1.0 / m.setpoint_rate;
  auto vehicle = std::make_unique<MavlinkVehicle>(settings, m, [this](const mavlink::Frame& f) {
    if (mavlink_port_) mavlink_port_->send(f);
  });
  if (!b.px4_events.empty()) {
    auto events = Px4Events::load(b.px4_events);
    if (!events) return make_error("ual.mavlink.px4_events: " + events.error().message);
    spdlog::info("PX4's events in words: {} events from {}", events->size(), b.px4_events);
    vehicle->set_event_words(std::make_shared<const Px4Events>(std::move(*events)));
  }
  mavlink_ = vehicle.get();
  vehicle_ = std::move(vehicle);
  payload_ = std::make_unique<MavlinkPayload>(b.payload, [this](const mavlink::Frame& f) {
    if (mavlink_port_) mavlink_port_->send(f);
  });
  payload_->on_camera_change([this](const CameraReading& c) { on_camera_change(c); });
  auto& p = ctx_.participant;
  gimbal_command_in_ = std::make_unique<Reader<msg::GimbalCommand>>(
      p, topics::gimbal_command.on(drone_id_), ctx_.loop,
      [this](const msg::GimbalCommand& c) {
        if (c.drone_id() != drone_id_) return;
        payload_->command_gimbal(convert::from_msg(c.attitude()).normalized(), mavlink_->telemetry().state().attitude,
                                 ctx_.clock.now());
      },
      [](const auto& c) { return convert::check(c); });
  camera_command_in_ = std::make_unique<Reader<msg::CameraCommand>>(
      p, topics::camera_command.on(drone_id_), ctx_.loop, [this](const msg::CameraCommand& c) {
        if (c.drone_id() != drone_id_) return;
        camera_shot_id_ = c.shot_id();
        camera_iso_ = c.iso();
        camera_white_balance_ = c.white_balance();
        payload_->command_camera({c.recording(), c.zoom(), c.autofocus()}, ctx_.clock.now());
      });
  gimbal_state_out_ = std::make_unique<Writer<msg::GimbalState>>(p, topics::gimbal_state.on(drone_id_));
  camera_state_out_ = std::make_unique<Writer<msg::CameraState>>(p, topics::camera_state.on(drone_id_));
  for (const Status& st : {gimbal_command_in_->status(), camera_command_in_->status(), gimbal_state_out_->status(),
                           camera_state_out_->status()}) {
    if (!st) return st;
  }
  plan_in_ = std::make_unique<Reader<msg::Plan>>(
      ctx_.participant, topics::plan, ctx_.loop,
      [this](const msg::Plan& plan) {
        if (plan.drone_id() == drone_id_) on_plan(plan);
      },
      [](const auto& plan) { return convert::check(plan); });
  spdlog::info("MAVLink backend on {} (autopilot {}, system {} component {}{})", url,
               m.autopilot ? mavlink::to_string(*m.autopilot) : "auto",
               m.autopilot_system_id ? std::to_string(*m.autopilot_system_id) : "the first heard",
               m.autopilot_component_id, signing_key_ ? ", signed" : "");
  return plan_in_->status();
}
Status UalComponent::activate() {
  ConfigReader r(ctx_.config);
  const double tick = 1.0 / r.get<double>("ual.tick_rate");
  if (auto st = r.status(); !st) return st;
  if (simulator_timing_) publish_profile(*simulator_timing_, "simulator");
  ctx_.loop.every(tick, [this] {
    vehicle_->tick(ctx_.clock.now());
    if (last_published_ && last_published_->flight_state() != convert::to_msg(vehicle_->flight_state()))
      publish_state(*last_published_);
    publish_notices();
  });
  if (mavlink_ != nullptr) {
    mavlink_port_ = std::make_unique<MavlinkPort>(ctx_.loop, std::move(mavlink_link_), signing_key_,
                                                  [this](const mavlink::Frame& f) { on_mavlink_frame(f); });
    ctx_.loop.every(mavlink_period_, [this] {
      mavlink_->update(ctx_.clock.now());
      payload_->tick(ctx_.clock.now());
    });
  }
  return {};
}

void UalComponent::on_vehicle_command(const msg::VehicleCommand& c) {
  const double now = ctx_.clock.now();
  last_command_ = c;
  Status st;
  switch (c.kind()) {
    case msg::VEHICLE_TAKE_OFF:
      st = vehicle_->take_off(c.target().z(), now);
      break;
    case msg::VEHICLE_LAND:
      st = vehicle_->land(now);
      break;
    case msg::VEHICLE_GO_TO:
      st = vehicle_->go_to(convert::from_msg(c.target()), c.yaw(), c.speed(), now);
      break;
    case msg::VEHICLE_HOLD:
      st = vehicle_->hold(now);
      break;
    default:
      st = make_error("arm/disarm are not vehicle-layer calls; take-off arms and landing disarms");
      break;
  }
  if (!st) {
    spdlog::warn("command {} refused: {}", static_cast<int>(c.kind()), st.error().message);
    publish_refusal(st.error().message);
  }
  publish_notices();
}

void UalComponent::publish_refusal(const std::string& reason) {
  msg::VehicleRefusal r;
  r.drone_id(drone_id_);
  r.command_seq(last_command_.seq());
  r.kind(last_command_.kind());
  r.reason(reason);
  r.stamp(ctx_.clock.now());
  vehicle_refusal_out_->write(r);
}

void UalComponent::publish_profile(const VehicleTiming& timing, const std::string& autopilot) {
  profile_sent_ = true;
  spdlog::info("vehicle timing ({}): take-off {:.1f} s to 10 m, landing {:.1f} s from 10 m, {:.1f} m/s^2",
               timing.source, takeoff_time(timing, 10.0), landing_time(timing, 10.0), timing.acceleration);
  vehicle_profile_out_->write(convert::to_msg(timing, drone_id_, autopilot, ctx_.clock.now()));
}

void UalComponent::publish_notices() {
  for (auto& n : vehicle_->take_notices()) {
    if (n.kind == VehicleNotice::Kind::Refusal) {
      publish_refusal(n.message);
      continue;
    }
    const AlarmKind kind = n.kind == VehicleNotice::Kind::BatteryLow ? AlarmKind::LowBattery : AlarmKind::Autopilot;
    alarm_out_->write(convert::to_msg(AlarmReport{drone_id_, kind, "", n.message, ctx_.clock.now()}));
  }
}

void UalComponent::on_autopilot_state(const msg::DroneState& s) {
  vehicle_->on_backend_state(convert::from_msg(s), ctx_.clock.now());
  publish_state(s);
}

void UalComponent::on_plan(const msg::Plan& plan) {
  if (frame_) return;  // the origin and the safety map are the mission's: the same in every revision
  const GeoPoint origin = convert::from_msg(plan.origin());
  frame_.emplace(origin);
  mavlink_->set_origin(origin);
  spdlog::info("mission origin {:.7f}, {:.7f}, {:.2f} m from plan revision {}", origin.lat, origin.lon, origin.alt,
               plan.revision());
  std::vector<GeoPoint> geofence;
  for (const auto& p : plan.safety().geofence()) geofence.push_back(convert::from_msg(p));
  std::vector<ZoneOutline> zones;
  for (const auto& z : plan.safety().no_fly_zones()) {
    ZoneOutline outline{{}, z.floor(), z.ceiling()};
    for (const auto& p : z.polygon()) outline.polygon.push_back(convert::from_msg(p));
    zones.push_back(std::move(outline));
  }
  const double ground = mavlink_->telemetry().has_position() ? mavlink_->telemetry().state().position.z() : 0.0;
  std::vector<std::string> skipped;
  mavlink_->set_fence(autopilot_fence(geofence, zones, ground, fence_full_height_, skipped));
  for (const auto& s : skipped) spdlog::warn("not in the autopilot's fence: {}", s);
}

void UalComponent::on_mavlink_frame(const mavlink::Frame& f) {
  const double now = ctx_.clock.now();
  const bool known = mavlink_->autopilot_system().has_value();
  auto st = mavlink_->on_frame(f, now);
  if (!known && mavlink_->autopilot_system())
    payload_->set_autopilot(*mavlink_->autopilot_system(), mavlink_->autopilot());
  if (!profile_sent_ && mavlink_->timing())
    publish_profile(*mavlink_->timing(), mavlink::to_string(*mavlink_->autopilot()));
  if (const auto g = payload_->on_frame(f, mavlink_->telemetry().state().attitude, now)) {
    msg::GimbalState out;
    out.drone_id(drone_id_);
    out.stamp(g->stamp);
    out.attitude(convert::to_msg(g->camera));
    out.joints(convert::to_msg(g->joints));
    out.rate(convert::to_msg(g->rate));
    out.at_limit(g->at_limit);
    gimbal_state_out_->write(out);
    return;
  }
  if (!st || !frame_) return;
  st->drone_id = drone_id_;
  publish_state(convert::to_msg(*st, *frame_));
}

void UalComponent::on_camera_change(const CameraReading& c) {
  msg::CameraState s;
  s.drone_id(drone_id_);
  s.recording(c.recording);
  s.zoom(c.zoom);
  s.autofocus(c.autofocus);
  s.iso(camera_iso_);  // not the camera's word: MAVLink has no command for it (docs/autopilots.md)
  s.white_balance(camera_white_balance_);
  s.shot_id(camera_shot_id_);
  s.recording_since(c.recording_since);
  s.problem(c.problem);
  s.stamp(ctx_.clock.now());
  camera_state_out_->write(s);
}

void UalComponent::publish_state(msg::DroneState s) {
  const double now = ctx_.clock.now();
  msg::DroneState out = std::move(s);
  out.flight_state(convert::to_msg(vehicle_->flight_state()));
  const VehicleState layer = vehicle_->state(now);
  out.setpoint_fresh(layer.setpoint_fresh);
  out.role(convert::to_msg(layer.role));
  vehicle_state_out_->write(out);
  last_published_ = out;
  if (now - last_fleet_ >= fleet_period_ - 1e-6) {
    last_fleet_ = now;
    send_fleet_state(out);
  }
}

void UalComponent::send_fleet_state(const msg::DroneState& s) {
  const auto delay = radio_->pass();
  if (!delay) return;
  if (*delay <= 0.0) {
    fleet_state_out_->write(s);
    return;
  }
  ctx_.loop.at(ctx_.clock.now() + *delay, [this, s] { fleet_state_out_->write(s); });
}

void UalComponent::deactivate() {
  if (mavlink_port_) {
    const auto c = mavlink_port_->counters();
    const auto& v = mavlink_->counters();
    spdlog::info(
        "MAVLink {}: {} frames in ({} lost, {} bad CRC, {} unknown, {} unsigned refused, {} from other "
        "systems), {} out ({} setpoints), {} refusals, {} modes lost; drag learnt {:.2f} /s",
        mavlink_port_->describe(), c.frames, c.lost, c.bad_crc, c.unknown_message, c.unsigned_refused, v.from_others,
        mavlink_port_->sent(), v.setpoints, v.refusals, v.mode_losses, mavlink_->drag().gain());
    mavlink_port_.reset();
  }
  if (radio_ && radio_->active()) {
    spdlog::info("simulated radio: {} fleet states sent, {} lost", radio_->passed(), radio_->lost());
  }
}

void UalComponent::send_command(const AutopilotCommand& command) {
  msg::VehicleCommand c;
  c.drone_id(drone_id_);
  c.seq(++seq_);
  c.kind(static_cast<msg::VehicleCommandKind>(static_cast<int>(command.kind)));
  c.target(convert::to_msg(command.target));
  c.yaw(command.yaw);
  c.speed(command.speed);
  c.stamp(ctx_.clock.now());
  autopilot_command_out_->write(c);
}

void UalComponent::send_velocity(const Vec3& velocity, double yaw_rate) {
  msg::VelocitySetpoint sp;
  sp.drone_id(drone_id_);
  sp.seq(++seq_);
  sp.velocity(convert::to_msg(velocity));
  sp.yaw_rate(yaw_rate);
  sp.stamp(ctx_.clock.now());
  autopilot_setpoint_out_->write(sp);
}

}  // namespace cf::ual
