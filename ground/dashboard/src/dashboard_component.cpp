#include "dashboard_component.hpp"

#include <unistd.h>

#include <filesystem>

#include "cf/common/clock.hpp"
#include "cf/components/convert.hpp"

namespace cf::dashboard {
namespace {

const char* mission_state_name(msg::MissionState s) {
  switch (s) {
    case msg::MISSION_LOADING:
      return "loading";
    case msg::MISSION_PLANNED:
      return "planned";
    case msg::MISSION_RUNNING:
      return "running";
    case msg::MISSION_COMPLETED:
      return "completed";
    case msg::MISSION_FAILED:
      return "failed";
  }
  return "unknown";
}

// The page's folder beside the executable's (build/bin -> build/share/cinefleet/dashboard).
std::string default_web_dir() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return (self.parent_path().parent_path() / "share" / "cinefleet" / "dashboard").string();
}

std::string reply_json(const std::string& key, const std::string& text) {
  return nlohmann::json{{key, text}}.dump();
}

}  // namespace

Status DashboardComponent::configure() {
  ConfigReader r(ctx_.config);
  web_settings_.bind = r.get<std::string>("dashboard.bind");
  web_settings_.port = r.get<int>("dashboard.port");
  web_settings_.web_dir = r.get<std::string>("dashboard.web_dir");
  web_settings_.leaflet_dir = r.get<std::string>("dashboard.leaflet_dir");
  web_settings_.push_period = 1.0 / r.get<double>("dashboard.push_rate");
  web_settings_.threads = r.get<int>("dashboard.connections");
  std::string token = r.get<std::string>("dashboard.token");
  if (auto st = r.status(); !st) return st;
  if (web_settings_.web_dir.empty()) web_settings_.web_dir = default_web_dir();
  if (!std::filesystem::exists(web_settings_.web_dir + "/index.html"))
    return make_error("dashboard.web_dir: no index.html in " + web_settings_.web_dir);
  // Beyond loopback only with a token: this run's, unless the host file gives one.
  const bool loopback = is_loopback(web_settings_.bind) || web_settings_.bind == "localhost";
  if (token.empty() && !loopback) token = make_token();
  view_ = std::make_unique<FleetView>(mission_);

  auto& p = ctx_.participant;
  auto& loop = ctx_.loop;
  mission_status_in_ = std::make_unique<Reader<msg::MissionStatus>>(
      p, topics::mission_status, loop, [this](const msg::MissionStatus& m) {
        if (m.mission_id() != mission_.id) return;
        update([&](FleetView& v) { v.on_mission(mission_state_name(m.state()), m.message(), m.stamp()); });
      });
  fleet_state_in_ = std::make_unique<Reader<msg::DroneState>>(
      p, topics::fleet_state.on_any_vehicle(), loop,
      [this](const msg::DroneState& m) { update([&](FleetView& v) { v.on_drone_state(convert::from_msg(m)); }); },
      [](const msg::DroneState& m) { return convert::check(m); });
  scheduler_status_in_ = std::make_unique<Reader<msg::SchedulerStatus>>(
      p, topics::scheduler_status.on_any_vehicle(), loop,
      [this](const msg::SchedulerStatus& m) { update([&](FleetView& v) { v.on_scheduler(convert::from_msg(m)); }); },
      [](const msg::SchedulerStatus& m) { return convert::check(m); });
  action_status_in_ = std::make_unique<Reader<msg::ActionStatus>>(
      p, topics::action_status.on_any_vehicle(), loop,
      [this](const msg::ActionStatus& m) { update([&](FleetView& v) { v.on_action(convert::from_msg(m)); }); });
  plan_in_ = std::make_unique<Reader<msg::Plan>>(
      p, topics::plan, loop,
      [this](const msg::Plan& m) { update([&](FleetView& v) { v.on_plan(convert::from_msg(m)); }); },
      [](const msg::Plan& m) { return convert::check(m); });
  event_in_ = std::make_unique<Reader<msg::Event>>(
      p, topics::event, loop,
      [this](const msg::Event& e) {
        if (e.mission_id() != mission_.id) return;
        update([&](FleetView& v) { v.on_event({e.event_id(), e.time(), convert::from_msg(e.source())}); });
      },
      [](const msg::Event& e) { return convert::check(e); });
  const auto on_alarm = [this](const msg::Alarm& m) {
    update([&](FleetView& v) { v.on_alarm(convert::from_msg(m)); });
  };
  const auto check_alarm = [](const msg::Alarm& m) { return convert::check(m); };
  alarm_in_ = std::make_unique<Reader<msg::Alarm>>(p, topics::alarm.on_any_vehicle(), loop, on_alarm, check_alarm);
  ground_alarm_in_ = std::make_unique<Reader<msg::Alarm>>(p, topics::ground_alarm, loop, on_alarm, check_alarm);
  target_estimate_in_ = std::make_unique<Reader<msg::TargetEstimate>>(
      p, topics::target_estimate.on_any_vehicle(), loop, [this](const msg::TargetEstimate& e) {
        TargetEstimateView t;
        t.target = e.target_id();
        t.estimator = e.estimator_drone();
        t.position = convert::from_msg(e.position());
        t.velocity = convert::from_msg(e.velocity());
        t.sigma = std::sqrt(std::max(0.0, 0.5 * (e.covariance()[0][0] + e.covariance()[1][1])));
        t.stale = e.stale();
        t.stamp = e.stamp();
        update([&](FleetView& v) { v.on_target(t); });
      });
  conflict_warning_in_ = std::make_unique<Reader<msg::ConflictWarning>>(
      p, topics::conflict_warning.on_any_vehicle(), loop,
      [this](const msg::ConflictWarning& w) {
        const ConflictView c{w.drone_id(), w.other_drone(), w.active(), w.enforced(), w.distance(), w.stamp()};
        update([&](FleetView& v) { v.on_conflict(c); });
      },
      [](const msg::ConflictWarning& w) { return convert::check(w); });
  event_request_out_ = std::make_unique<Writer<msg::EventRequest>>(p, topics::event_request);
  ground_alarm_out_ = std::make_unique<Writer<msg::Alarm>>(p, topics::ground_alarm);
  for (const Status& st : {mission_status_in_->status(), fleet_state_in_->status(), scheduler_status_in_->status(),
                           action_status_in_->status(), plan_in_->status(), event_in_->status(), alarm_in_->status(),
                           ground_alarm_in_->status(), target_estimate_in_->status(), conflict_warning_in_->status(),
                           event_request_out_->status(), ground_alarm_out_->status()}) {
    if (!st) return st;
  }
  WebHandlers handlers;
  handlers.changes = [this](std::uint64_t since) {
    const std::lock_guard lock(view_mutex_);
    // The pages are usually at the same revision: what one asked for, the next gets without a new dump.
    if (const auto hit = pushed_.find(since); hit != pushed_.end() && hit->second.first == view_->revision())
      return std::make_pair(hit->second.second, view_->revision());
    auto changes = view_->changes_since(since);
    changes["now"] = ctx_.clock.now();  // the page's mission clock between pushes
    changes["rate"] = ctx_.clock.rate();
    // Mission time 0 in Unix ms: a page on this machine measures how old each sample is when it arrives.
    changes["epoch_ms"] = static_cast<double>(wall_now_ns()) * 1e-6 - 1000.0 * ctx_.clock.now() / ctx_.clock.rate();
    if (pushed_.size() > 64) pushed_.clear();
    auto& slot = pushed_[since];
    slot = {view_->revision(), changes.dump()};
    return std::make_pair(slot.second, view_->revision());
  };

  handlers.command = [this](const std::string& path, const std::string& body, const std::string& who) {
    return command(path, body, who);
  };
  handlers.camera = [this](const std::string& drone) { return camera(drone); };
  web_ = std::make_unique<WebServer>(web_settings_, AccessPolicy{token}, std::move(handlers));
  if (auto st = web_->start(); !st) return st;
  const std::string address = "http://" + web_settings_.bind + ":" + std::to_string(web_->port()) + "/";
  // Printed once, on standard output too: `cinefleet run --dashboard` shows it to the director.
  const std::string line = "dashboard: " + address + (token.empty() ? "" : "?token=" + token);
  spdlog::info("{}", loopback ? line : "dashboard: " + address + " (token printed on standard output)");
  std::cout << line << std::endl;
  return {};
}

Status DashboardComponent::activate() {
  ctx_.loop.every(1.0 * ctx_.clock.rate(), [this] { forget_unwatched_cameras(); });
  return {};
}

std::optional<CameraFrame> DashboardComponent::camera(const std::string& drone) {
  if (mission_.drone(drone) == nullptr) return std::nullopt;
  bool first = false;
  CameraFrame frame;
  {
    const std::lock_guard lock(camera_mutex_);
    first = camera_asked_.count(drone) == 0;
    camera_asked_[drone] = std::chrono::steady_clock::now();
    if (const auto it = frames_.find(drone); it != frames_.end()) frame = it->second;
  }
  if (first) ctx_.loop.post([this, drone] { watch_camera(drone); });
  if (frame.detections.empty()) frame.detections = "{}";
  return frame;
}

void DashboardComponent::watch_camera(const std::string& drone) {
  if (camera_image_in_.count(drone) != 0) return;
  spdlog::info("a page watches {}'s camera", drone);
  camera_image_in_[drone] = std::make_unique<Reader<msg::CameraImage>>(
      ctx_.participant, topics::camera_image.on(drone), ctx_.loop, [this](const msg::CameraImage& m) {
        const std::lock_guard lock(camera_mutex_);
        auto& f = frames_[m.drone_id()];
        f.jpeg.assign(m.data().begin(), m.data().end());
        f.stamp = m.stamp();
      });
  image_detections_in_[drone] = std::make_unique<Reader<msg::ImageDetections>>(
      ctx_.participant, topics::image_detections.on(drone), ctx_.loop, [this](const msg::ImageDetections& m) {
        nlohmann::json blobs = nlohmann::json::array();
        for (const auto& b : m.blobs()) blobs.push_back({{"u", b.u()}, {"v", b.v()}, {"area", b.area()}});
        const nlohmann::json d{{"stamp", m.stamp()},
                               {"width", m.intrinsics().width()},
                               {"height", m.intrinsics().height()},
                               {"blobs", blobs}};
        const std::lock_guard lock(camera_mutex_);
        frames_[m.drone_id()].detections = d.dump();
      });
}

void DashboardComponent::forget_unwatched_cameras() {
  std::vector<std::string> forgotten;
  {
    const std::lock_guard lock(camera_mutex_);
    const auto now = std::chrono::steady_clock::now();
    for (auto it = camera_asked_.begin(); it != camera_asked_.end();) {
      if (now - it->second < std::chrono::seconds(5)) {
        ++it;
        continue;
      }
      forgotten.push_back(it->first);
      frames_.erase(it->first);
      it = camera_asked_.erase(it);
    }
  }
  for (const auto& drone : forgotten) {
    spdlog::info("no page watches {}'s camera any more", drone);
    camera_image_in_.erase(drone);
    image_detections_in_.erase(drone);
  }
}

void DashboardComponent::deactivate() {
  if (web_) web_->stop();
}

WebReply DashboardComponent::command(const std::string& path, const std::string& body, const std::string& who) {
  ParsedCommand parsed;
  std::string refused;
  {
    const std::lock_guard lock(view_mutex_);
    parsed = parse_command(path, body, *view_);
    if (parsed.command)
      if (const auto* e = std::get_if<RaiseEvent>(&*parsed.command)) refused = events_gate_.admit(e->event, *view_);
  }
  if (!parsed.command) {
    spdlog::warn("command {} from {} refused ({}): {}", path, who, parsed.status, parsed.error);
    return {parsed.status, reply_json("error", parsed.error)};
  }
  if (!refused.empty()) {
    spdlog::warn("command {} from {} refused (409): {}", path, who, refused);
    return {409, reply_json("error", refused)};
  }
  const double now = ctx_.clock.now();
  if (const auto* e = std::get_if<RaiseEvent>(&*parsed.command)) {
    spdlog::info("command from {} at t={:.3f}: raise {}", who, now, e->event);
    ctx_.loop.post([this, event = e->event, who, now] {
      msg::EventRequest r;
      r.event_id(event);
      r.requester("dashboard " + who);
      r.source(msg::EVENT_MANUAL);
      r.time(now);
      r.stamp(ctx_.clock.now());
      event_request_out_->write(r);
    });
    return {200, reply_json("raised", e->event)};
  }
  const auto& a = std::get<RaiseAlarm>(*parsed.command);
  spdlog::info("command from {} at t={:.3f}: alarm for {}: {}", who, now, a.drone.empty() ? "every drone" : a.drone,
               a.message);
  ctx_.loop.post([this, a] {
    ground_alarm_out_->write(
        convert::to_msg(AlarmReport{kGroundSource, AlarmKind::Operator, a.drone, a.message, ctx_.clock.now()}));
  });
  return {200, reply_json("alarm", a.drone.empty() ? "every drone" : a.drone)};
}

}  // namespace cf::dashboard
