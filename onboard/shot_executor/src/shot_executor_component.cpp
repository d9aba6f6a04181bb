#include "shot_executor_component.hpp"

#include <array>
#include <string_view>

#include "cf/common/shots/camera_model.hpp"
#include "cf/components/convert.hpp"

namespace cf::executor {
namespace {

msg::VehicleCommandKind to_msg(VehicleRequest::Kind k) {
  switch (k) {
    case VehicleRequest::Kind::TakeOff:
      return msg::VEHICLE_TAKE_OFF;
    case VehicleRequest::Kind::Land:
      return msg::VEHICLE_LAND;
    case VehicleRequest::Kind::GoTo:
      return msg::VEHICLE_GO_TO;
    case VehicleRequest::Kind::Hold:
      return msg::VEHICLE_HOLD;
  }
  return msg::VEHICLE_HOLD;
}

constexpr std::array<std::pair<std::string_view, WhiteBalance>, 5> kWhiteBalances{
    {{"auto", WhiteBalance::Auto},
     {"daylight", WhiteBalance::Daylight},
     {"cloudy", WhiteBalance::Cloudy},
     {"tungsten", WhiteBalance::Tungsten},
     {"fluorescent", WhiteBalance::Fluorescent}}};

Result<WhiteBalance> parse_white_balance(const std::string& key, const std::string& text) {
  std::string names;
  for (const auto& [name, value] : kWhiteBalances) {
    if (name == text) return value;
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  return make_error(key + ": unknown white balance '" + text + "' (one of " + names + ")");
}

msg::WhiteBalance to_msg(WhiteBalance w) {
  switch (w) {
    case WhiteBalance::Auto:
      return msg::WB_AUTO;
    case WhiteBalance::Daylight:
      return msg::WB_DAYLIGHT;
    case WhiteBalance::Cloudy:
      return msg::WB_CLOUDY;
    case WhiteBalance::Tungsten:
      return msg::WB_TUNGSTEN;
    case WhiteBalance::Fluorescent:
      return msg::WB_FLUORESCENT;
  }
  return msg::WB_AUTO;
}

}  // namespace

Status ShotExecutorComponent::configure() {
  ConfigReader r(ctx_.config);
  ExecutorSettings s;  // NOLINT(readability-identifier-length)
  control_period_ = 1.0 / r.get<double>("shot_executor.control_rate");
  s.rt_smoothing_bandwidth = r.get<double>("shot_executor.rt_smoothing_bandwidth");
  s.arrival_radius = r.get<double>("shot_executor.arrival_radius");
  s.corner_radius = r.get<double>("shot_executor.corner_radius");
  s.corner_max_turn_deg = r.get<double>("shot_executor.corner_max_turn_deg");
  s.arrival_speed = r.get<double>("shot_executor.arrival_speed");
  s.takeoff_tolerance = r.get<double>("shot_executor.takeoff_tolerance");
  s.navigation_timeout_margin = r.get<double>("shot_executor.navigation_timeout_margin");
  s.takeoff_refusals = r.get<int>("shot_executor.takeoff_refusals");
  s.takeoff_arming_timeout = r.get<double>("shot_executor.takeoff_arming_timeout");
  s.iso = r.get<std::uint32_t>("shot_executor.camera_iso");
  const auto white_balance = parse_white_balance("shot_executor.camera_white_balance",
                                                 r.get<std::string>("shot_executor.camera_white_balance"));
  if (!white_balance) return make_error(white_balance.error().message);
  s.white_balance = *white_balance;
  s.target_hold_time = r.get<double>("shot_executor.target_hold_time");
  // The director's silence is the link's or the page's, in wall time; the executor runs on mission time.
  manual_ = ManualGimbal(r.get<double>("shot_executor.manual_gimbal_timeout") * ctx_.clock.rate());
  s.target_lookahead = r.get<double>("shot_executor.target_lookahead");
  s.vision_timeout = r.get<double>("shot_executor.vision.timeout");
  s.vision_gate = deg2rad(r.get<double>("shot_executor.vision.gate_deg"));
  s.vision_min_confidence = r.get<double>("shot_executor.vision.min_confidence");
  s.vision_enabled = r.get<bool>("shot_executor.vision.enabled");
  s.tracking.kp = r.get<double>("shot_executor.tracking.kp");
  s.tracking.kp_z = r.get<double>("shot_executor.tracking.kp_z");
  s.tracking.max_speed = r.get<double>("shot_executor.tracking.max_speed");
  s.tracking.max_vertical_speed = r.get<double>("shot_executor.tracking.max_vertical_speed");
  s.tracking.max_acceleration = r.get<double>("shot_executor.tracking.max_acceleration");
  s.tracking.kp_yaw = r.get<double>("shot_executor.tracking.kp_yaw");
  s.tracking.max_yaw_rate = r.get<double>("shot_executor.tracking.max_yaw_rate");
  s.gimbal.kp = r.get<double>("shot_executor.gimbal.kp");
  s.gimbal.ki = r.get<double>("shot_executor.gimbal.ki");
  s.gimbal.integral_limit = r.get<double>("shot_executor.gimbal.integral_limit");
  s.gimbal.max_rate = r.get<double>("shot_executor.gimbal.max_rate");
  s.gimbal.shaping_step = deg2rad(r.get<double>("shot_executor.gimbal.shaping_step_deg"));
  warning_timeout_ = r.get<double>("shot_executor.avoidance.warning_timeout");
  preferred_period_ = 1.0 / r.get<double>("shot_executor.avoidance.preferred_velocity_rate");
  if (auto st = r.status(); !st) return st;
  if (s.takeoff_refusals < 1) return make_error("shot_executor.takeoff_refusals must be at least 1");
  executor_ = std::make_unique<ShotExecutor>(s);

  auto& p = ctx_.participant;
  auto& loop = ctx_.loop;
  executor_command_in_ = std::make_unique<Reader<msg::ExecutorCommand>>(
      p, topics::executor_command.on(drone_id_), loop,
      [this](const msg::ExecutorCommand& c) {
        if (c.drone_id() != drone_id_) return;
        // The scheduler's view of the vehicle can be ahead of ours: an order that comes before our first
        // vehicle state waits for it instead of being lost.
        pending_order_ = convert::from_msg(c);
        if (vehicle_) take_pending_order();
      },
      [](const auto& c) { return convert::check(c); });
  vehicle_state_in_ = std::make_unique<Reader<msg::DroneState>>(
      p, topics::vehicle_state.on(drone_id_), loop,
      [this](const msg::DroneState& m) {
        if (m.drone_id() != drone_id_) return;
        vehicle_ = convert::from_msg(m);
        if (pending_order_) take_pending_order();
      },
      [](const auto& m) { return convert::check(m); });
  gimbal_state_in_ = std::make_unique<Reader<msg::GimbalState>>(
      p, topics::gimbal_state.on(drone_id_), loop,
      [this](const msg::GimbalState& g) {
        if (g.drone_id() != drone_id_) return;
        camera_ = convert::from_msg(g.attitude()).normalized().toRotationMatrix();
        gimbal_at_limit_ = g.at_limit();
        has_gimbal_ = true;
      },
      [](const auto& g) { return convert::check(g); });
  image_detections_in_ = std::make_unique<Reader<msg::ImageDetections>>(
      p, topics::image_detections.on(drone_id_), loop,
      [this](const msg::ImageDetections& d) {
        if (d.drone_id() != drone_id_) return;
        CameraIntrinsics k;
        k.width = static_cast<int>(d.intrinsics().width());
        k.height = static_cast<int>(d.intrinsics().height());
        k.fx = d.intrinsics().fx();
        k.fy = d.intrinsics().fy();
        k.cx = d.intrinsics().cx();
        k.cy = d.intrinsics().cy();
        const Mat3 camera = convert::from_msg(d.pose().attitude()).normalized().toRotationMatrix();
        VisualFix fix;
        fix.stamp = d.stamp();
        fix.camera_position = convert::from_msg(d.pose().position());
        for (const auto& b : d.blobs()) {
          fix.blobs.push_back({line_of_sight(k, camera, Vec2(b.u(), b.v())), b.confidence(), b.area()});
        }
        vision_ = std::move(fix);
      },
      [](const msg::ImageDetections& d) {
        const auto& k = d.intrinsics();
        return k.fx() > 0 && k.fy() > 0 && std::isfinite(k.cx()) && std::isfinite(k.cy())
                   ? std::string()
                   : std::string("bad intrinsics");
      });
  target_estimate_in_ = std::make_unique<Reader<msg::TargetEstimate>>(
      p, topics::target_estimate.on(drone_id_), loop,
      [this](const msg::TargetEstimate& e) {
        if (e.estimator_drone() != drone_id_) return;  // this drone's own tracker
        targets_[e.target_id()] = {convert::from_msg(e.position()), convert::from_msg(e.velocity()), e.stamp(),
                                   e.stale()};
      },
      [](const msg::TargetEstimate& e) {
        const bool finite = std::isfinite(e.position().x()) && std::isfinite(e.position().y()) &&
                            std::isfinite(e.position().z()) && std::isfinite(e.velocity().x()) &&
                            std::isfinite(e.velocity().y()) && std::isfinite(e.velocity().z());
        return finite ? std::string() : "non-finite estimate of " + e.target_id();
      });
  conflict_warning_in_ = std::make_unique<Reader<msg::ConflictWarning>>(
      p, topics::conflict_warning.on(drone_id_), loop, [this](const msg::ConflictWarning& w) { on_warning(w); },
      ReaderOptions<msg::ConflictWarning>{[](const auto& w) { return convert::check(w); },
                                          [this](const msg::ConflictWarning& w) { return w.drone_id() == drone_id_; },
                                          false});
  vehicle_refusal_in_ = std::make_unique<Reader<msg::VehicleRefusal>>(
      p, topics::vehicle_refusal.on(drone_id_), loop,
      [this](const msg::VehicleRefusal& refusal) {
        if (refusal.drone_id() != drone_id_) return;
        spdlog::warn("the vehicle refused command {}: {}", refusal.command_seq(), refusal.reason());
        refusal_ = VehicleRefusal{refusal.reason(), refusal.stamp()};
      },
      [](const auto& refusal) { return convert::check(refusal); });
  gimbal_override_in_ = std::make_unique<Reader<msg::GimbalOverride>>(
      p, topics::gimbal_override, ctx_.loop,
      [this](const msg::GimbalOverride& o) {
        if (o.drone_id() != drone_id_) return;
        manual_.on_hand({o.taken(), o.pan_rate(), o.tilt_rate(), o.zoom(), o.autofocus(), o.who()}, ctx_.clock.now());
      },
      [](const auto& o) { return convert::check(o); });
  preferred_velocity_out_ =
      std::make_unique<Writer<msg::VelocitySetpoint>>(p, topics::preferred_velocity.on(drone_id_));
  vehicle_command_out_ = std::make_unique<Writer<msg::VehicleCommand>>(p, topics::vehicle_command.on(drone_id_));
  velocity_setpoint_out_ = std::make_unique<Writer<msg::VelocitySetpoint>>(p, topics::velocity_setpoint.on(drone_id_));
  gimbal_command_out_ = std::make_unique<Writer<msg::GimbalCommand>>(p, topics::gimbal_command.on(drone_id_));
  camera_command_out_ = std::make_unique<Writer<msg::CameraCommand>>(p, topics::camera_command.on(drone_id_));
  executor_status_out_ = std::make_unique<Writer<msg::ExecutorStatus>>(p, topics::executor_status.on(drone_id_));
  for (const Status& st :
       {executor_command_in_->status(), vehicle_state_in_->status(), gimbal_state_in_->status(),
        vehicle_command_out_->status(), velocity_setpoint_out_->status(), gimbal_command_out_->status(),
        camera_command_out_->status(), executor_status_out_->status(), target_estimate_in_->status(),
        image_detections_in_->status(), conflict_warning_in_->status(), preferred_velocity_out_->status(),
        vehicle_refusal_in_->status(), gimbal_override_in_->status()}) {
    if (!st) return st;
  }
  return {};
}

Status ShotExecutorComponent::activate() {
  ctx_.loop.every(control_period_, [this] { control_step(); });
  return {};
}

Inputs ShotExecutorComponent::inputs() const {
  // A warning counts while fresh: the "over" message may be lost (telemetry QoS), or its writer gone.
  const bool avoiding = ctx_.clock.now() <= avoidance_until_;
  return Inputs{*vehicle_,
                camera_,
                targets_,
                gimbal_at_limit_,
                has_gimbal_,
                vision_ ? &*vision_ : nullptr,
                avoiding ? &avoidance_ : nullptr,
                refusal_ ? &*refusal_ : nullptr};
}

void ShotExecutorComponent::on_warning(const msg::ConflictWarning& w) {
  if (!w.active() || !w.enforced()) {
    avoidance_until_ = -1e9;
    return;
  }
  avoidance_ = AvoidanceCommand{convert::from_msg(w.avoidance_velocity()), w.other_drone()};
  avoidance_until_ = w.stamp() + warning_timeout_;
}

void ShotExecutorComponent::take_pending_order() {
  const ExecutorOrder order = *pending_order_;
  pending_order_.reset();
  ExecutorOutputs out;
  executor_->on_order(order, inputs(), ctx_.clock.now(), out);
  publish(out);
  // Step exactly at a shot's start time (or now, when it has passed), so drones sharing an event start
  // together instead of on their own control-loop phase.
  if (order.kind == ExecutorOrderKind::StartShot) {
    if (order.start_time > ctx_.clock.now()) {
      ctx_.loop.at(order.start_time, [this] { control_step(); });
    } else {
      control_step();
    }
  }
}

void ShotExecutorComponent::control_step() {
  if (!vehicle_) return;
  ExecutorOutputs out;
  executor_->step(inputs(), ctx_.clock.now(), out);
  publish(out);
}

void ShotExecutorComponent::publish(ExecutorOutputs& out) {
  const double now = ctx_.clock.now();
  manual_.apply(camera_, now, out);
  if (out.vehicle) {
    msg::VehicleCommand c;
    c.drone_id(drone_id_);
    c.seq(++seq_);
    c.kind(to_msg(out.vehicle->kind));
    c.target(convert::to_msg(out.vehicle->target));
    c.yaw(out.vehicle->yaw);
    c.speed(out.vehicle->speed);
    c.stamp(now);
    vehicle_command_out_->write(c);
  }
  if (out.preferred_velocity && now - last_preferred_ >= preferred_period_ - 1e-6) {
    last_preferred_ = now;
    msg::VelocitySetpoint sp;
    sp.drone_id(drone_id_);
    sp.seq(seq_);
    sp.velocity(convert::to_msg(*out.preferred_velocity));
    sp.stamp(now);
    sp.role(convert::to_msg(out.role));
    preferred_velocity_out_->write(sp);
  }
  if (out.velocity) {
    msg::VelocitySetpoint sp;
    sp.drone_id(drone_id_);
    sp.seq(++seq_);
    sp.velocity(convert::to_msg(out.velocity->velocity));
    sp.yaw_rate(out.velocity->yaw_rate);
    sp.stamp(now);
    sp.role(convert::to_msg(out.role));
    if (const auto& ref = out.velocity->reference) {
      msg::TrajectoryReference r;
      r.position(convert::to_msg(ref->position));
      r.velocity(convert::to_msg(ref->velocity));
      r.acceleration(convert::to_msg(ref->acceleration));
      sp.has_reference(true);
      sp.reference(r);
    }
    velocity_setpoint_out_->write(sp);
  }
  if (out.gimbal_rate) {
    msg::GimbalCommand g;
    g.drone_id(drone_id_);
    g.rate(convert::to_msg(*out.gimbal_rate));
    g.attitude(convert::to_msg(out.gimbal_attitude.value_or(Quat(camera_)).normalized()));
    g.stamp(now);
    gimbal_command_out_->write(g);
  }
  if (out.camera) {
    msg::CameraCommand c;
    c.drone_id(drone_id_);
    c.recording(out.camera->recording);
    c.zoom(out.camera->zoom);
    c.autofocus(out.camera->autofocus);
    c.iso(out.camera->iso);
    c.white_balance(to_msg(out.camera->white_balance));
    c.shot_id(out.camera->shot_id);
    c.stamp(now);
    camera_command_out_->write(c);
  }
  for (const auto& note : out.notes) spdlog::info("{}", note);
  if (out.report) {
    if (out.report->state == ActionState::Failed) {
      spdlog::warn("action {} failed: {} ({} target estimates known)", out.report->action_index, out.report->reason,
                   targets_.size());
    }
    executor_status_out_->write(convert::to_msg(*out.report, drone_id_, now));
  }
}

}  // namespace cf::executor
