#include "dashboard_component.hpp"

#include <unistd.h>

#include <filesystem>

#include "cf/common/clock.hpp"
#include "cf/components/convert.hpp"
#include "view_feed.hpp"

namespace cf::dashboard {
namespace {

std::filesystem::path own_bin_dir() {
  std::error_code ec;
  return std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
}

// The page's folder beside the executable's (build/bin -> build/share/cinefleet/dashboard).
std::string default_web_dir() {
  return (own_bin_dir().parent_path() / "share" / "cinefleet" / "dashboard").string();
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
  const double resend_rate = r.get<double>("dashboard.gimbal.resend_rate");
  hold_page_timeout_ = r.get<double>("dashboard.gimbal.page_timeout");
  std::string token = r.get<std::string>("dashboard.token");
  StudioSettings studio;
  studio.bin_dir = own_bin_dir().string();
  studio.work_dir = r.get<std::string>("dashboard.studio_dir");
  studio.recordings_dir = r.get<std::string>("dashboard.recordings_dir");
  studio.preview_speed = r.get<double>("dashboard.preview.speed");
  studio.preview_timeout = r.get<double>("dashboard.preview.timeout");
  const std::string tiles = r.get<std::string>("dashboard.tiles");
  if (auto st = r.status(); !st) return st;
  if (resend_rate < 2.0) return make_error("dashboard.gimbal.resend_rate: at least 2 Hz (the drone lets go after 1 s)");
  resend_period_ = 1.0 / resend_rate;
  if (!tiles.empty()) {
    auto source = TileSource::open(tiles);
    if (!source) return source.error();
    tiles_ = std::move(*source);
    spdlog::info("map tiles from {} (zoom {} to {})", tiles, tiles_->min_zoom(), tiles_->max_zoom());
  }
  if (web_settings_.web_dir.empty()) web_settings_.web_dir = default_web_dir();
  if (!std::filesystem::exists(web_settings_.web_dir + "/index.html"))
    return make_error("dashboard.web_dir: no index.html in " + web_settings_.web_dir);
  // Beyond loopback only with a token: this run's, unless the host file gives one.
  const bool loopback = is_loopback(web_settings_.bind) || web_settings_.bind == "localhost";
  if (token.empty() && !loopback) token = make_token();
  view_ = std::make_unique<FleetView>(mission_);
  studio_ = std::make_unique<Studio>(studio, mission_);

  auto& p = ctx_.participant;
  auto& loop = ctx_.loop;
  // Every sample into the view under its lock (the HTTP threads read it).
  const auto into_view = [this](const auto& m) { update([&](FleetView& v) { feed(v, m); }); };
  const auto checked = [](const auto& m) { return convert::check(m); };
  mission_status_in_ = std::make_unique<Reader<msg::MissionStatus>>(p, topics::mission_status, loop,
                                                                    [this, into_view](const msg::MissionStatus& m) {
                                                                      if (m.mission_id() == mission_.id) into_view(m);
                                                                    });
  mission_log_in_ = std::make_unique<Reader<msg::MissionLog>>(p, topics::mission_log, loop,
                                                              [this, into_view](const msg::MissionLog& m) {
                                                                if (m.mission_id() == mission_.id) into_view(m);
                                                              });
  fleet_state_in_ =
      std::make_unique<Reader<msg::DroneState>>(p, topics::fleet_state.on_any_vehicle(), loop, into_view, checked);
  scheduler_status_in_ = std::make_unique<Reader<msg::SchedulerStatus>>(p, topics::scheduler_status.on_any_vehicle(),
                                                                        loop, into_view, checked);
  action_status_in_ =
      std::make_unique<Reader<msg::ActionStatus>>(p, topics::action_status.on_any_vehicle(), loop, into_view);
  plan_in_ = std::make_unique<Reader<msg::Plan>>(p, topics::plan, loop, into_view, checked);
  event_in_ = std::make_unique<Reader<msg::Event>>(
      p, topics::event, loop,
      [this, into_view](const msg::Event& e) {
        if (e.mission_id() == mission_.id) into_view(e);
      },
      checked);
  alarm_in_ = std::make_unique<Reader<msg::Alarm>>(p, topics::alarm.on_any_vehicle(), loop, into_view, checked);
  ground_alarm_in_ = std::make_unique<Reader<msg::Alarm>>(p, topics::ground_alarm, loop, into_view, checked);
  target_estimate_in_ =
      std::make_unique<Reader<msg::TargetEstimate>>(p, topics::target_estimate.on_any_vehicle(), loop, into_view);
  conflict_warning_in_ = std::make_unique<Reader<msg::ConflictWarning>>(p, topics::conflict_warning.on_any_vehicle(),
                                                                        loop, into_view, checked);
  event_request_out_ = std::make_unique<Writer<msg::EventRequest>>(p, topics::event_request);
  ground_alarm_out_ = std::make_unique<Writer<msg::Alarm>>(p, topics::ground_alarm);
  gimbal_override_out_ = std::make_unique<Writer<msg::GimbalOverride>>(p, topics::gimbal_override);
  mission_edit_out_ = std::make_unique<Writer<msg::MissionEdit>>(p, topics::mission_edit);
  for (const Status& st : {mission_status_in_->status(), mission_log_in_->status(), fleet_state_in_->status(),
                           scheduler_status_in_->status(), action_status_in_->status(), plan_in_->status(),
                           event_in_->status(), alarm_in_->status(), ground_alarm_in_->status(),
                           target_estimate_in_->status(), conflict_warning_in_->status(), event_request_out_->status(),
                           ground_alarm_out_->status(), gimbal_override_out_->status(), mission_edit_out_->status()}) {
    if (!st) return st;
  }
  WebHandlers handlers;
  handlers.changes = [this](std::uint64_t since) {
    const std::lock_guard lock(view_mutex_);
    // The pages are mostly at the same revision: the sections one was sent, the next gets without a new
    // dump (the load bench: 1.5 % of a core with it, 2.6 % without). The clock fields are fresh each time.
    if (pushed_.size() > 64 && pushed_.count(since) == 0) pushed_.clear();  // pages far behind: start over
    auto& cached = pushed_[since];
    if (cached.first != view_->revision() || cached.second.empty())
      cached = {view_->revision(), view_->changes_since(since).dump()};
    // Mission time 0 in Unix ms: a page on this machine measures how old each sample is when it arrives.
    const double now = ctx_.clock.now();
    const nlohmann::json clock{
        {"now", now},  // the page's mission clock between pushes
        {"rate", ctx_.clock.rate()},
        {"epoch_ms", static_cast<double>(wall_now_ns()) * 1e-6 - 1000.0 * now / ctx_.clock.rate()}};
    std::string text = clock.dump();
    text.back() = ',';
    text += cached.second.substr(1);
    return std::make_pair(std::move(text), view_->revision());
  };

  handlers.command = [this](const std::string& path, const std::string& body, const std::string& who) {
    return command(path, body, who);
  };
  handlers.camera = [this](const std::string& drone) { return camera(drone); };
  handlers.tiles = tiles_.get();
  handlers.query = [this](const std::string& path, const std::map<std::string, std::string>& params) {
    return studio_->get(path, params);
  };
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
  ctx_.loop.every(resend_period_, [this] { resend_holds(); });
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
  if (frame.gimbal.empty()) frame.gimbal = "{}";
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
  gimbal_state_in_[drone] = std::make_unique<Reader<msg::GimbalState>>(
      ctx_.participant, topics::gimbal_state.on(drone), ctx_.loop,
      [this](const msg::GimbalState& m) {
        const Vec3 axis = convert::from_msg(m.attitude()) * Vec3::UnitX();
        const nlohmann::json g{{"stamp", m.stamp()},
                               {"heading_deg", rad2deg(std::atan2(axis.x(), axis.y()))},
                               {"tilt_deg", rad2deg(std::asin(std::clamp(-axis.z(), -1.0, 1.0)))},
                               {"at_limit", m.at_limit()}};
        const std::lock_guard lock(camera_mutex_);
        frames_[m.drone_id()].gimbal = g.dump();
      },
      [](const msg::GimbalState& m) { return convert::check(m); });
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
    gimbal_state_in_.erase(drone);
  }
}

void DashboardComponent::deactivate() {
  if (web_) web_->stop();
  studio_.reset();  // a preview still running is stopped
}

WebReply DashboardComponent::command(const std::string& path, const std::string& body, const std::string& who) {
  if (path.rfind("/api/design/", 0) == 0) return studio_->post(path, body, who);
  ParsedCommand parsed;
  std::string refused;
  const double now = ctx_.clock.now();
  {
    const std::lock_guard lock(view_mutex_);
    parsed = parse_command(path, body, *view_, who);
    if (parsed.command) {
      if (const auto* e = std::get_if<RaiseEvent>(&*parsed.command)) refused = events_gate_.admit(e->event, *view_);
      if (const auto* t = std::get_if<TakeOut>(&*parsed.command)) view_->on_taken_out(t->kind, t->id, who, now);
      // The view holds the hand at once: a second page asking in the same instant is refused.
      if (const auto* h = std::get_if<HoldGimbal>(&*parsed.command)) {
        const HandView* held = view_->hand(h->drone);
        if (!h->taken) {
          view_->on_hand(h->drone, std::nullopt);
        } else if (held == nullptr || held->zoom != h->zoom || held->autofocus != h->autofocus) {
          view_->on_hand(h->drone, HandView{who, held ? held->since : now, h->zoom, h->autofocus});
        }
      }
    }
  }
  if (!parsed.command) {
    spdlog::warn("command {} from {} refused ({}): {}", path, who, parsed.status, parsed.error);
    return {parsed.status, reply_json("error", parsed.error)};
  }
  if (!refused.empty()) {
    spdlog::warn("command {} from {} refused (409): {}", path, who, refused);
    return {409, reply_json("error", refused)};
  }
  if (const auto* h = std::get_if<HoldGimbal>(&*parsed.command)) {
    ctx_.loop.post([this, h = *h, who] { hold_gimbal(h, who); });
    return {200, nlohmann::json{{"gimbal", h->drone}, {"taken", h->taken}}.dump()};
  }
  if (const auto* t = std::get_if<TakeOut>(&*parsed.command)) {
    spdlog::info("command from {} at t={:.3f}: take {} {} out", who, now, t->kind, t->id);
    ctx_.loop.post([this, t = *t, who] {
      msg::MissionEdit m;
      m.mission_id(mission_.id);
      m.kind(t.kind == "drone" ? msg::EDIT_TAKE_OUT_DRONE : msg::EDIT_TAKE_OUT_SHOT);
      m.id(t.id);
      m.requester("dashboard " + who);
      m.stamp(ctx_.clock.now());
      mission_edit_out_->write(m);
    });
    return {200, nlohmann::json{{"taken_out", t->id}}.dump()};
  }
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

namespace cf::dashboard {

void DashboardComponent::hold_gimbal(const HoldGimbal& h, const std::string& who) {
  const double now = ctx_.clock.now();
  const auto it = holds_.find(h.drone);
  if (!h.taken) {
    if (it == holds_.end()) return;
    spdlog::info("command from {} at t={:.3f}: {}'s gimbal handed back", who, now, h.drone);
    holds_.erase(it);
    write_hold(h.drone, h, who);
    return;
  }
  // The stick's every move is not a log line; taking it and the lens are.
  if (it == holds_.end()) {
    spdlog::info("command from {} at t={:.3f}: {}'s gimbal taken by hand (zoom {:.2f}, {})", who, now, h.drone, h.zoom,
                 h.autofocus ? "autofocus" : "manual focus");
  } else if (it->second.command.zoom != h.zoom || it->second.command.autofocus != h.autofocus) {
    spdlog::info("command from {} at t={:.3f}: {}'s lens by hand: zoom {:.2f}, {}", who, now, h.drone, h.zoom,
                 h.autofocus ? "autofocus" : "manual focus");
  }
  holds_[h.drone] = Hold{h, who, std::chrono::steady_clock::now()};
  write_hold(h.drone, h, who);
}

void DashboardComponent::resend_holds() {
  const auto wall = std::chrono::steady_clock::now();
  for (auto it = holds_.begin(); it != holds_.end();) {
    const auto& [drone, hold] = *it;
    if (std::chrono::duration<double>(wall - hold.heard).count() <= hold_page_timeout_) {
      write_hold(drone, hold.command, hold.who);
      ++it;
      continue;
    }
    spdlog::warn("{}'s gimbal handed back: no word from {} for {:.1f} s (its page closed or lost)", drone, hold.who,
                 hold_page_timeout_);
    HoldGimbal released = hold.command;
    released.taken = false;
    write_hold(drone, released, hold.who);
    update([&](FleetView& v) { v.on_hand(drone, std::nullopt); });
    it = holds_.erase(it);
  }
}

void DashboardComponent::write_hold(const std::string& drone, const HoldGimbal& h, const std::string& who) {
  msg::GimbalOverride o;
  o.drone_id(drone);
  o.taken(h.taken);
  o.pan_rate(h.taken ? h.pan : 0.0);
  o.tilt_rate(h.taken ? h.tilt : 0.0);
  o.zoom(h.zoom);
  o.autofocus(h.autofocus);
  o.who("dashboard " + who);
  o.stamp(ctx_.clock.now());
  gimbal_override_out_->write(o);
}

}  // namespace cf::dashboard
