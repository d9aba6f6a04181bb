#pragma once
// The dashboard's HTTP side (cpp-httplib, Debian's libcpp-httplib-dev): the page and its scripts from the
// build's share folder, Leaflet from Debian's libjs-leaflet, the view as JSON (GET /api/state?since=R)
// and pushed as Server-Sent Events (GET /api/stream), commands as JSON POSTs. Every request passes the
// access policy; every command is logged with who and when. A client that stops reading has its own
// connection thread and a bounded wait: it never blocks the others.
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "cf/common/result.hpp"
#include "cf/dashboard/access.hpp"
#include "cf/dashboard/tile_source.hpp"

namespace httplib {
class Server;
}

namespace cf::dashboard {

struct WebSettings {
  std::string bind = "127.0.0.1";
  int port = 8080;
  std::string web_dir;  // index.html, app.js, style.css
  std::string leaflet_dir = "/usr/share/javascript/leaflet";
  double push_period = 0.1;  // s of wall time between two pushes to a client
  int threads = 24;          // connections served at once (each SSE client holds one)
};

struct WebReply {
  int status = 200;
  std::string body;  // JSON
};

// A drone's latest camera frame and what the visual detector found in it.
struct CameraFrame {
  std::string jpeg;
  double stamp = 0.0;
  std::string detections;  // JSON: {"stamp", "width", "height", "blobs": [{"u", "v", "area"}]}, "{}" when none
  // JSON: {"stamp", "heading_deg" (of the optical axis, clockwise from north), "tilt_deg" (below the
  // horizon)}, "{}" before the gimbal's first state.
  std::string gimbal;
};

struct WebHandlers {
  // The view's changes after revision `since` (0: all), as JSON text, and the revision they bring.
  std::function<std::pair<std::string, std::uint64_t>(std::uint64_t since)> changes;
  std::function<WebReply(const std::string& path, const std::string& body, const std::string& who)> command;
  // A drone's camera as a page asks for it: null when the drone is unknown; an empty frame before the first.
  std::function<std::optional<CameraFrame>(const std::string& drone)> camera;
  // GET /api/replays, /api/replay?file=F, /api/design/preview (the replays and the designed mission's
  // preview), with the request's parameters.
  std::function<WebReply(const std::string& path, const std::map<std::string, std::string>& params)> query;
  // Map tiles (GET /tiles/Z/X/Y) and what the page needs to draw them (GET /api/tiles), when configured.
  const TileSource* tiles = nullptr;
};

class WebServer {
 public:
  WebServer(WebSettings settings, AccessPolicy policy, WebHandlers handlers);
  ~WebServer();
  WebServer(const WebServer&) = delete;
  WebServer& operator=(const WebServer&) = delete;
  // Binds and serves on a thread of its own; error when the address cannot be bound.
  Status start();
  void stop();
  [[nodiscard]] int port() const { return bound_port_; }

 private:
  void routes();
  WebSettings settings_;
  AccessPolicy policy_;
  WebHandlers handlers_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  int bound_port_ = 0;
};

}  // namespace cf::dashboard
