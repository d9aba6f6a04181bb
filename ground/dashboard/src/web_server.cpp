#include "web_server.hpp"

#include <httplib.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <nlohmann/json.hpp>

namespace cf::dashboard {
namespace {

HttpRequestView view_of(const httplib::Request& req) {
  HttpRequestView v;
  v.method = req.method;
  v.remote_address = req.remote_addr;
  v.host = req.get_header_value("Host");
  v.origin = req.get_header_value("Origin");
  v.authorization = req.get_header_value("Authorization");
  v.cookie = req.get_header_value("Cookie");
  v.token_parameter = req.get_param_value("token");
  return v;
}

void reply_error(httplib::Response& res, int status, const std::string& why) {
  res.status = status;
  res.set_content(nlohmann::json{{"error", why}}.dump(), "application/json");
}

}  // namespace

WebServer::WebServer(WebSettings settings, AccessPolicy policy, WebHandlers handlers)
    : settings_(std::move(settings)),
      policy_(std::move(policy)),
      handlers_(std::move(handlers)),
      server_(std::make_unique<httplib::Server>()) {}

WebServer::~WebServer() {
  stop();
}

void WebServer::routes() {
  auto& s = *server_;
  const int threads = settings_.threads;
  s.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  s.set_write_timeout(2, 0);  // a client that stops reading loses its connection, nobody else waits
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    const AccessDecision d = decide_access(policy_, view_of(req));
    if (!d.allowed()) {
      spdlog::warn("{} {} from {}: {} ({})", req.method, req.path, req.remote_addr, d.status, d.reason);
      reply_error(res, d.status, d.reason);
      return httplib::Server::HandlerResponse::Handled;
    }
    if (d.set_cookie)
      res.set_header("Set-Cookie",
                     std::string(kTokenCookie) + "=" + policy_.token + "; Path=/; HttpOnly; SameSite=Strict");
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.Get("/api/state", [this](const httplib::Request& req, httplib::Response& res) {
    std::uint64_t since = 0;
    const std::string text = req.get_param_value("since");
    if (!text.empty() && std::from_chars(text.data(), text.data() + text.size(), since).ec != std::errc())
      return reply_error(res, 400, "since: '" + text + "' is not a revision");
    res.set_content(handlers_.changes(since).first, "application/json");
  });
  s.Get("/api/stream", [this](const httplib::Request&, httplib::Response& res) {
    auto since = std::make_shared<std::uint64_t>(0);
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider("text/event-stream", [this, since](std::size_t, httplib::DataSink& sink) {
      if (stopping_) return false;
      auto [text, revision] = handlers_.changes(*since);
      if (revision != *since || *since == 0) {
        const std::string event = "data: " + text + "\n\n";
        if (!sink.write(event.data(), event.size())) return false;
        *since = std::max<std::uint64_t>(revision, 1);
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(settings_.push_period));
      return !stopping_;
    });
  });
  s.Get(R"(/api/camera/([\w.-]+)\.jpg)", [this](const httplib::Request& req, httplib::Response& res) {
    const auto frame = handlers_.camera(req.matches[1]);
    if (!frame) return reply_error(res, 404, "no drone " + std::string(req.matches[1]));
    if (frame->jpeg.empty()) {  // asked for the first time: its camera is being read now
      res.status = 204;
      return;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Stamp", std::to_string(frame->stamp));
    res.set_content(frame->jpeg, "image/jpeg");
  });
  s.Get(R"(/api/camera/([\w.-]+)\.json)", [this](const httplib::Request& req, httplib::Response& res) {
    const auto frame = handlers_.camera(req.matches[1]);
    if (!frame) return reply_error(res, 404, "no drone " + std::string(req.matches[1]));
    res.set_content(R"({"detections":)" + frame->detections + R"(,"gimbal":)" + frame->gimbal + "}",
                    "application/json");
  });
  s.Get("/api/tiles", [this](const httplib::Request&, httplib::Response& res) {
    if (handlers_.tiles == nullptr) return res.set_content("null", "application/json");  // ENU metres only
    res.set_content(nlohmann::json{{"url", "/tiles/{z}/{x}/{y}"},
                                   {"min_zoom", handlers_.tiles->min_zoom()},
                                   {"max_zoom", handlers_.tiles->max_zoom()},
                                   {"attribution", handlers_.tiles->attribution()}}
                        .dump(),
                    "application/json");
  });
  s.Get(R"(/tiles/(\d+)/(\d+)/(\d+))", [this](const httplib::Request& req, httplib::Response& res) {
    const auto tile =
        handlers_.tiles == nullptr
            ? std::nullopt
            : handlers_.tiles->get(std::stoi(req.matches[1]), std::stoi(req.matches[2]), std::stoi(req.matches[3]));
    if (!tile) return reply_error(res, 404, "no tile " + req.path);
    res.set_header("Cache-Control", "max-age=3600");
    res.set_content(tile->bytes, tile->content_type);
  });
  s.Get(R"(/api/(replays|replay|design/preview))", [this](const httplib::Request& req, httplib::Response& res) {
    std::map<std::string, std::string> params;
    for (const auto& [key, value] : req.params) params[key] = value;
    const WebReply r = handlers_.query(req.path, params);
    res.status = r.status;
    res.set_content(r.body, "application/json");
  });
  s.Post(R"(/api/([\w/]+))", [this](const httplib::Request& req, httplib::Response& res) {
    // A page names itself (a random id per page load): its posts come over several connections.
    const std::string page = req.get_header_value("X-Cinefleet-Page");
    const bool named = !page.empty() && page.size() <= 32 &&
                       std::all_of(page.begin(), page.end(), [](char c) { return std::isalnum(c) != 0; });
    const std::string who = req.remote_addr + (named ? " page " + page : ":" + std::to_string(req.remote_port));
    const WebReply r = handlers_.command(req.path, req.body, who);
    res.status = r.status;
    res.set_content(r.body, "application/json");
  });
  s.set_mount_point("/vendor/leaflet", settings_.leaflet_dir);
  s.set_mount_point("/", settings_.web_dir);
}

Status WebServer::start() {
  routes();
  if (settings_.port == 0) {
    bound_port_ = server_->bind_to_any_port(settings_.bind);
  } else if (server_->bind_to_port(settings_.bind, settings_.port)) {
    bound_port_ = settings_.port;
  }
  if (bound_port_ <= 0)
    return make_error("dashboard: cannot listen on " + settings_.bind + ":" + std::to_string(settings_.port) +
                      " (in use, or not an address of this host)");
  thread_ = std::thread([this] { server_->listen_after_bind(); });
  return {};
}

void WebServer::stop() {
  stopping_ = true;
  if (server_) server_->stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace cf::dashboard
