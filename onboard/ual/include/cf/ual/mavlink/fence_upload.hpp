#pragma once
// The mission's geofence and no-fly zones given to the autopilot as its own fence (MAVLink mission
// protocol, mission type FENCE): MISSION_COUNT, then each MISSION_ITEM_INT the autopilot asks for (with
// MISSION_REQUEST_INT or MISSION_REQUEST), until its MISSION_ACK. An inclusion polygon (the geofence) and exclusion polygons
// (the zones), vertices in WGS-84 (FENCE_POLYGON_VERTEX_INCLUSION / _EXCLUSION, param1 the polygon's
// vertex count). The autopilot then enforces them if the companion computer dies.
//
// A fence polygon has no altitudes: a zone that does not reach the ground (a bridge, a power line) or
// that the planner may overfly (its ceiling below `full_height`) would make the autopilot stop a drone
// on a path the planner allowed, so those are not uploaded (and listed).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/geodesy.hpp"
#include "cf/ual/mavlink/command_sender.hpp"

namespace cf::ual {

struct FencePolygon {
  bool inclusion = true;
  std::vector<GeoPoint> vertices;
};

struct ZoneOutline {
  std::vector<GeoPoint> polygon;
  double floor = 0.0;  // m above the mission origin
  double ceiling = 0.0;
};

// The polygons the autopilot is given of a geofence and zones; `skipped` says which zones are left out
// and why.
std::vector<FencePolygon> autopilot_fence(const std::vector<GeoPoint>& geofence, const std::vector<ZoneOutline>& zones,
                                          double ground, double full_height, std::vector<std::string>& skipped);

class FenceUpload {
 public:
  struct Settings {
    std::uint8_t target_system = 1;
    std::uint8_t target_component = 1;
    double timeout = 1.0;  // s for the autopilot's next request or its answer
    int retries = 3;
  };
  // The autopilot's answer: accepted, or why not ("MAV_MISSION_DENIED (14)", "no answer ...").
  using Done = std::function<void(bool accepted, const std::string& why)>;
  FenceUpload(const Settings& settings, mavlink::FrameSink sink) : s_(settings), sink_(std::move(sink)) {}
  void start(const std::vector<FencePolygon>& polygons, double now, Done done);
  // MISSION_REQUEST_INT, MISSION_REQUEST or MISSION_ACK of the fence type; other frames are ignored.
  void on_message(const mavlink::Message& m, double now);
  void tick(double now);
  void set_target_system(std::uint8_t system) { s_.target_system = system; }
  [[nodiscard]] bool busy() const { return done_ != nullptr; }
  [[nodiscard]] std::size_t items() const { return items_.size(); }

 private:
  struct Item {
    std::uint16_t command;
    int vertex_count;
    GeoPoint vertex;
  };
  void send_count(double now);
  void send_item(std::size_t seq, double now);
  void finish(bool accepted, const std::string& why);
  Settings s_;
  mavlink::FrameSink sink_;
  std::vector<Item> items_;
  Done done_;
  double last_heard_ = 0.0;
  int tries_ = 0;
};

}  // namespace cf::ual
