#include "simulator_component.hpp"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "cf/components/convert.hpp"
#include "cf/simulator/camera_renderer.hpp"

namespace cf::sim {
namespace {

// simulator.vehicles: "all" (nullopt), "none" (empty) or drone ids separated by commas.
Result<std::optional<std::vector<std::string>>> served_vehicles(const std::string& setting, const Mission& mission) {
  if (setting == "all") return std::optional<std::vector<std::string>>{};
  std::vector<std::string> ids;
  if (setting == "none") return std::optional<std::vector<std::string>>{ids};
  std::size_t from = 0;
  while (from <= setting.size()) {
    const auto comma = std::min(setting.find(',', from), setting.size());
    const std::string id = setting.substr(from, comma - from);
    const bool known =
        std::any_of(mission.drones.begin(), mission.drones.end(), [&](const DroneSpec& d) { return d.id == id; });
    if (!known) {
      return make_error("simulator.vehicles: '" + id + "' is not a drone of mission " + mission.id +
                        " (expected all, none, or drone ids separated by commas)");
    }
    ids.push_back(id);
    from = comma + 1;
  }
  return std::optional<std::vector<std::string>>{ids};
}

}  // namespace

SimulatorComponent::SimulatorComponent(ComponentContext& ctx, Mission mission, std::string truth_dir)
    : ctx_(ctx), mission_(std::move(mission)), frame_(mission_.origin), truth_dir_(std::move(truth_dir)) {}

Status SimulatorComponent::configure() {
  ConfigReader r(ctx_.config);
  SimSettings s;
  physics_dt_ = 1.0 / r.get<double>("simulator.physics_rate");
  state_period_ = 1.0 / r.get<double>("simulator.state_rate");
  truth_period_ = 1.0 / r.get<double>("simulator.truth_rate");
  s.seed = r.get<unsigned>("simulator.seed");
  s.limits.max_horizontal_speed = r.get<double>("simulator.vehicle.max_horizontal_speed");
  s.limits.max_climb_rate = r.get<double>("simulator.vehicle.max_climb_rate");
  s.limits.max_descent_rate = r.get<double>("simulator.vehicle.max_descent_rate");
  s.limits.max_acceleration = r.get<double>("simulator.vehicle.max_acceleration");
  s.limits.velocity_time_constant = r.get<double>("simulator.vehicle.velocity_time_constant");
  s.limits.max_yaw_rate = r.get<double>("simulator.vehicle.max_yaw_rate");
  s.limits.yaw_time_constant = r.get<double>("simulator.vehicle.yaw_time_constant");
  s.battery_effort_gain = r.get<double>("simulator.vehicle.battery_effort_gain");
  s.autopilot.takeoff_speed = r.get<double>("simulator.autopilot.takeoff_speed");
  s.autopilot.landing_speed = r.get<double>("simulator.autopilot.landing_speed");
  s.autopilot.position_gain = r.get<double>("simulator.autopilot.position_gain");
  s.autopilot.offboard_timeout = r.get<double>("simulator.autopilot.offboard_timeout");
  s.gimbal.rate_time_constant = r.get<double>("simulator.gimbal.rate_time_constant");
  s.gimbal.max_rate = r.get<double>("simulator.gimbal.max_rate");
  s.gimbal.pan_limit = deg2rad(r.get<double>("simulator.gimbal.pan_limit_deg"));
  s.gimbal.tilt_min = deg2rad(r.get<double>("simulator.gimbal.tilt_min_deg"));
  s.gimbal.tilt_max = deg2rad(r.get<double>("simulator.gimbal.tilt_max_deg"));
  s.gimbal.roll_limit = deg2rad(r.get<double>("simulator.gimbal.roll_limit_deg"));
  s.gimbal_command_timeout = r.get<double>("simulator.gimbal.command_timeout");
  s.gps_rate = r.get<double>("simulator.gps.rate");
  s.gps_delay = r.get<double>("simulator.gps.delay");
  image_period_ = 1.0 / r.get<double>("simulator.camera.image_rate");
  jpeg_quality_ = r.get<int>("simulator.camera.jpeg_quality");
  const auto vehicles = r.get<std::string>("simulator.vehicles");
  target_devices_ = r.get<bool>("simulator.target_devices");
  if (auto st = r.status(); !st) return st;
  s.target_devices = target_devices_;
  auto only = served_vehicles(vehicles, mission_);
  if (!only) return only.error();
  s.only_vehicles = *only;
  world_ = std::make_unique<SimWorld>(mission_, s);
  // One simulator of several sharing the folder (a host's own vehicle) names its file by its drones.
  std::string drones_file = only->has_value() ? "" : "truth_drones.csv";
  if (only->has_value() && !only->value().empty()) {
    drones_file = "truth_drones";
    for (const auto& id : only->value()) drones_file += "-" + id;
    drones_file += ".csv";
  }
  truth_ = std::make_unique<TruthRecorder>(truth_dir_, drones_file, target_devices_);

  if (auto st = make_mavlink_vehicles(); !st) return st;
  return make_endpoints();
}

Status SimulatorComponent::make_mavlink_vehicles() {
  ConfigReader r(ctx_.config);
  const bool enabled = r.get<bool>("simulator.mavlink.enabled");
  const auto dialect = r.get<std::string>("simulator.mavlink.dialect");
  const auto bind = r.get<std::string>("simulator.mavlink.bind");
  const int base_port = r.get<int>("simulator.mavlink.base_port");
  MavlinkServerSettings s;
  s.offboard_loss_timeout = r.get<double>("simulator.mavlink.offboard_loss_timeout");
  s.guided_timeout = r.get<double>("simulator.mavlink.guided_timeout");
  s.camera_max_zoom = r.get<double>("simulator.mavlink.camera_max_zoom");
  s.reject_fence = r.get<bool>("simulator.mavlink.reject_fence");
  s.battery_low = r.get<double>("simulator.mavlink.battery_low");
  s.booted_before = r.get<double>("simulator.mavlink.booted_before");
  const auto key = r.get<std::string>("simulator.mavlink.signing_key");
  if (auto st = r.status(); !st) return st;
  if (!enabled) return {};
  auto parsed_key = parse_signing_key(key, "simulator.mavlink.signing_key");
  if (!parsed_key) return parsed_key.error();
  mavlink_key_ = *parsed_key;
  if (dialect == "px4") {
    s.dialect = mavlink::Autopilot::Px4;
  } else if (dialect == "ardupilot") {
    s.dialect = mavlink::Autopilot::ArduPilot;
  } else {
    return make_error("simulator.mavlink.dialect: '" + dialect + "' (expected px4 or ardupilot)");
  }
  for (auto& d : world_->drones()) {
    // Drone i of the mission (from 0) on base_port + i, whichever host simulates it.
    const auto it = std::find_if(mission_.drones.begin(), mission_.drones.end(),
                                 [&](const DroneSpec& spec) { return spec.id == d->id; });
    const int index = static_cast<int>(it - mission_.drones.begin());
    const int port = base_port + index;
    const std::string url = "udp://" + bind + ":" + std::to_string(port);
    auto link = mavlink::open_link(url);
    if (!link) return make_error("simulator.mavlink: " + link.error().message);
    auto& v = mavlink_[d->id];
    v.link = std::move(*link);
    MavlinkServerSettings own = s;
    // PX4's instance N is system N + 1 (ArduPilot's SITL are all system 1 unless told otherwise).
    if (s.dialect == mavlink::Autopilot::Px4) own.system_id = static_cast<std::uint8_t>(index + 1);
    v.server = std::make_unique<MavlinkVehicleServer>(*d, frame_, own, [&v](const mavlink::Frame& f) {
      if (v.port) v.port->send(f);
    });
    spdlog::info("{}'s autopilot ({}) on MAVLink {}", d->id, dialect, url);
  }
  return {};
}

Status SimulatorComponent::make_endpoints() {
  auto& p = ctx_.participant;
  auto& loop = ctx_.loop;
  std::vector<std::string> served;
  for (const auto& d : world_->drones()) served.push_back(d->id);
  std::vector<Status> made;
  if (!served.empty() && mavlink_.empty()) {
    autopilot_command_in_ = std::make_unique<Reader<msg::VehicleCommand>>(
        p, topics::autopilot_command.on(served), loop, [this](const auto& c) { on_autopilot_command(c); },
        [](const auto& c) { return convert::check(c); });
    autopilot_setpoint_in_ = std::make_unique<Reader<msg::VelocitySetpoint>>(
        p, topics::autopilot_setpoint.on(served), loop,
        [this](const msg::VelocitySetpoint& c) {
          advance_physics();
          auto* d = world_->drone(c.drone_id());
          if (d != nullptr && !d->autopilot_link_lost(ctx_.clock.now()))
            d->autopilot.velocity(convert::from_msg(c.velocity()), c.yaw_rate(), ctx_.clock.now());
        },
        [](const auto& c) { return convert::check(c); });
    made = {autopilot_command_in_->status(), autopilot_setpoint_in_->status()};
  }
  if (!served.empty() && mavlink_.empty()) {
    gimbal_command_in_ = std::make_unique<Reader<msg::GimbalCommand>>(
        p, topics::gimbal_command.on(served), loop,
        [this](const msg::GimbalCommand& c) {
          advance_physics();
          if (auto* d = world_->drone(c.drone_id())) d->command_gimbal(convert::from_msg(c.rate()), ctx_.clock.now());
        },
        [](const auto& c) { return convert::check(c); });
    camera_command_in_ = std::make_unique<Reader<msg::CameraCommand>>(p, topics::camera_command.on(served), loop,
                                                                      [this](const auto& c) { on_camera_command(c); });
    made.insert(made.end(), {gimbal_command_in_->status(), camera_command_in_->status()});
  }
  event_in_ = std::make_unique<Reader<msg::Event>>(
      p, topics::event, loop,
      [this](const msg::Event& e) {
        advance_physics();
        world_->on_event(e.event_id(), e.time());
      },
      [](const auto& e) { return convert::check(e); });
  made.push_back(event_in_->status());
  if (target_devices_) {
    target_measurement_out_ = std::make_unique<Writer<msg::TargetMeasurement>>(p, topics::target_measurement);
    target_truth_out_ = std::make_unique<Writer<msg::TargetTruth>>(p, topics::target_truth);
    made.insert(made.end(), {target_measurement_out_->status(), target_truth_out_->status()});
  }
  for (const auto& id : served) {
    auto& out = vehicle_out_[id];
    // Where MAVLink serves the drone's autopilot, gimbal and camera, their states are the vehicle layer's
    // to publish; the video stays here (a camera's video is a stream of its own, not MAVLink).
    if (mavlink_.count(id) == 0) {
      out.autopilot_state_out = std::make_unique<Writer<msg::DroneState>>(p, topics::autopilot_state.on(id));
      out.gimbal_state_out = std::make_unique<Writer<msg::GimbalState>>(p, topics::gimbal_state.on(id));
      out.camera_state_out = std::make_unique<Writer<msg::CameraState>>(p, topics::camera_state.on(id));
      made.insert(made.end(),
                  {out.autopilot_state_out->status(), out.gimbal_state_out->status(), out.camera_state_out->status()});
    }
    out.camera_image_out = std::make_unique<Writer<msg::CameraImage>>(p, topics::camera_image.on(id));
    out.drone_truth_out = std::make_unique<Writer<msg::DroneTruth>>(p, topics::drone_truth.on(id));
    made.insert(made.end(), {out.camera_image_out->status(), out.drone_truth_out->status()});
  }
  for (const Status& st : made) {
    if (!st) return st;
  }
  return {};
}

void SimulatorComponent::record_truth() {
  advance_physics();
  const TruthRows rows = truth_rows(ctx_.clock.now(), *world_, target_devices_);
  truth_->record(rows);
  for (const auto& d : rows.drones) {
    const auto out = vehicle_out_.find(d.id);
    // Written matched or not: the writer keeps the last seconds for a recorder that matches late.
    if (out == vehicle_out_.end()) continue;
    msg::DroneTruth m;
    m.drone_id(d.id);
    m.stamp(rows.time);
    m.position(convert::to_msg(d.position));
    m.velocity(convert::to_msg(d.velocity));
    m.acceleration(convert::to_msg(d.acceleration));
    m.yaw(d.yaw);
    m.battery(d.battery);
    m.flight_state(convert::to_msg(d.flight_state));
    m.camera(convert::to_msg(d.camera));
    m.gimbal_rate(convert::to_msg(d.gimbal_rate));
    m.recording(d.recording);
    out->second.drone_truth_out->write(m);
  }
  for (const auto& t : rows.targets) {
    msg::TargetTruth m;
    m.target_id(t.id);
    m.stamp(rows.time);
    m.position(convert::to_msg(t.position));
    m.velocity(convert::to_msg(t.velocity));
    target_truth_out_->write(m);
  }
}

Status SimulatorComponent::activate() {
  last_step_ = ctx_.clock.now();
  // The physics advances in fixed steps up to each moment the world is read or changed (a publication,
  // a truth row, an image, a command), in the order they come, so its results are those of a timer at
  // every step. Only the targets' GPS devices need a wake at every step (a fix is due a delay after it
  // was taken); a simulator of vehicles alone wakes at its publication rates (a drone's process 60
  // times a second instead of 100, with its components' 50 and 20 Hz).
  if (target_devices_) ctx_.loop.every(physics_dt_, [this] { deliver_fixes(); });
  ctx_.loop.every(state_period_, [this] { publish_state(); });
  ctx_.loop.every(truth_period_, [this] { record_truth(); });
  ctx_.loop.every(1.0, [this] { truth_->flush(); });
  ctx_.loop.every(image_period_, [this] { publish_images(); });
  for (auto& [id, v] : mavlink_) {
    v.port = std::make_unique<MavlinkPort>(ctx_.loop, std::move(v.link), mavlink_key_,
                                           [this, server = v.server.get()](const mavlink::Frame& f) {
                                             advance_physics();
                                             server->on_frame(f, ctx_.clock.now());
                                           });
  }
  return {};
}

void SimulatorComponent::deactivate() {
  for (auto& [id, v] : mavlink_) {
    const auto c = v.port->counters();
    spdlog::info(
        "{}'s autopilot on MAVLink {}: {} frames in ({} lost, {} bad CRC, {} unsigned refused, {} badly "
        "signed, {} replayed, {} for another system), {} out, {} held back by an injected link cut",
        id, v.port->describe(), c.frames, c.lost, c.bad_crc, c.unsigned_refused, c.bad_signature, c.replayed,
        v.server->ignored(), v.port->sent(), v.server->cut());
    v.port.reset();
  }
  truth_->flush();
}

void SimulatorComponent::advance_physics() {
  // After a stall (a loaded machine) catch up by stepping several times, at most 50.
  const double now = ctx_.clock.now();
  int steps = 0;
  while (last_step_ + physics_dt_ <= now && steps < 50) {
    last_step_ += physics_dt_;
    world_->step(last_step_, physics_dt_);
    ++steps;
  }
  if (steps == 50) last_step_ = now;
}

void SimulatorComponent::deliver_fixes() {
  advance_physics();
  const auto fixes = world_->deliver_fixes(ctx_.clock.now());
  for (const auto& f : fixes) {
    msg::TargetMeasurement m;
    m.target_id(f.target_id);
    m.seq(++fix_seq_);
    m.stamp(f.fix.taken_at);
    m.position(convert::to_msg(f.fix.position));
    m.geo(convert::to_msg(frame_.to_geo(f.fix.position)));
    m.sigma(f.fix.sigma);
    m.has_velocity(true);
    m.velocity(convert::to_msg(f.fix.velocity));
    m.velocity_sigma(f.fix.velocity_sigma);
    target_measurement_out_->write(m);
  }
}

void SimulatorComponent::publish_state() {
  advance_physics();
  const double now = ctx_.clock.now();
  for (auto& d : world_->drones()) {
    auto& out = vehicle_out_.at(d->id);
    if (const auto it = mavlink_.find(d->id); it != mavlink_.end()) {
      it->second.server->update(now);
      continue;
    }
    if (!d->autopilot_link_lost(now)) out.autopilot_state_out->write(convert::to_msg(d->sensed(now), frame_));
    msg::GimbalState g;
    g.drone_id(d->id);
    g.stamp(now);
    g.attitude(convert::to_msg(Quat(d->gimbal.camera())));
    g.joints(convert::to_msg(d->gimbal.joints()));
    g.rate(convert::to_msg(d->gimbal.rate()));
    g.at_limit(d->gimbal.at_limit());
    out.gimbal_state_out->write(g);
  }
}

void SimulatorComponent::publish_images() {
  advance_physics();
  const double now = ctx_.clock.now();
  std::vector<TargetAppearance> targets;
  for (std::size_t i = 0; i < world_->targets().size(); ++i) {
    const auto& target = world_->targets()[i];
    if (!target.hidden(now)) targets.push_back({target.position(now), 1.0, target_colour(i)});
  }
  std::vector<uchar> jpeg;
  for (auto& d : world_->drones()) {
    auto& out = vehicle_out_.at(d->id);
    if (out.camera_image_out->matched() == 0) continue;  // rendering costs; nobody looks
    const CameraIntrinsics k = intrinsics_for_zoom(d->camera.zoom);
    const Mat3 camera = d->gimbal.camera();
    const Vec3 position = d->model.position();
    const cv::Mat view = render_view(k, camera, position, targets);
    cv::imencode(".jpg", view, jpeg, {cv::IMWRITE_JPEG_QUALITY, jpeg_quality_});
    msg::CameraImage m;
    m.drone_id(d->id);
    m.stamp(now);
    m.intrinsics().width(static_cast<std::uint32_t>(k.width));
    m.intrinsics().height(static_cast<std::uint32_t>(k.height));
    m.intrinsics().fx(k.fx);
    m.intrinsics().fy(k.fy);
    m.intrinsics().cx(k.cx);
    m.intrinsics().cy(k.cy);
    m.pose().attitude(convert::to_msg(Quat(camera)));
    m.pose().position(convert::to_msg(position));
    m.encoding("jpeg");
    m.data(std::vector<std::uint8_t>(jpeg.begin(), jpeg.end()));
    out.camera_image_out->write(m);
  }
}

void SimulatorComponent::on_autopilot_command(const msg::VehicleCommand& c) {
  SimDrone* d = world_->drone(c.drone_id());
  if (d == nullptr) return;
  advance_physics();
  const double now = ctx_.clock.now();
  if (d->autopilot_link_lost(now)) return;  // an injected fault: the command never reaches it
  auto& ap = d->autopilot;
  switch (c.kind()) {
    case msg::VEHICLE_ARM:
      if (d->arming_refused(now)) {
        spdlog::warn("{}'s autopilot does not arm: its pre-arm checks fail (an injected fault)", d->id);
        break;
      }
      ap.arm(now);
      break;
    case msg::VEHICLE_DISARM:
      ap.disarm();
      break;
    case msg::VEHICLE_TAKE_OFF:
      ap.take_off(c.target().z(), now);
      break;
    case msg::VEHICLE_LAND:
      ap.land();
      break;
    case msg::VEHICLE_GO_TO:
      ap.go_to(convert::from_msg(c.target()), c.yaw(), c.speed());
      break;
    case msg::VEHICLE_HOLD:
      ap.hold();
      break;
  }
}

void SimulatorComponent::on_camera_command(const msg::CameraCommand& c) {
  SimDrone* d = world_->drone(c.drone_id());
  if (d == nullptr) return;
  auto& cam = d->camera;
  const double now = ctx_.clock.now();
  if (c.recording() && !cam.recording) cam.recording_since = now;
  if (!c.recording()) cam.recording_since = -1.0;
  cam.recording = c.recording();
  cam.zoom = c.zoom();
  cam.autofocus = c.autofocus();
  cam.iso = c.iso();
  cam.white_balance = static_cast<int>(c.white_balance());
  cam.shot_id = c.shot_id();
  msg::CameraState s;
  s.drone_id(d->id);
  s.recording(cam.recording);
  s.zoom(cam.zoom);
  s.autofocus(cam.autofocus);
  s.iso(cam.iso);
  s.white_balance(c.white_balance());
  s.shot_id(cam.shot_id);
  s.recording_since(cam.recording_since);
  s.stamp(now);
  vehicle_out_.at(d->id).camera_state_out->write(s);
}

}  // namespace cf::sim
