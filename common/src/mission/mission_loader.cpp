#include "cf/common/mission/mission_loader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "cf/common/mission/kml_map.hpp"
#include "cf/common/mission/mission_xml_import.hpp"
#include "cf/common/mission/yaml_reader.hpp"
#include "cf/common/shots/target_motion.hpp"

namespace cf {
namespace {

// The physical range of every numeric field (docs/mission-format.md, "Ranges"): what can be given to a
// multirotor over the Earth filming runners, bikes, boats and cars. Whether a value is wise (a speed the
// drone reaches, a shot that fits) is the rules' and the planner's to say.
constexpr NumberRange kLatitude{-90.0, 90.0, "degrees"};
constexpr NumberRange kLongitude{-180.0, 180.0, "degrees"};
// Metres above mean sea level: from the Dead Sea's shore to above any multirotor's ceiling.
constexpr NumberRange kAltitude{-500.0, 10000.0, "m"};
// The local frame is a flat east-north-up plane about the origin, good for tens of kilometres.
constexpr NumberRange kLocalHorizontal{-100000.0, 100000.0, "m"};
constexpr NumberRange kLocalUp{-1000.0, 10000.0, "m"};
constexpr NumberRange kTime{0.0, 86400.0, "s"};  // mission times and durations: within a day
constexpr NumberRange kCharge{0.0, 1.0, ""};     // battery, full = 1
constexpr NumberRange kDroneSpeed{0.0, 50.0, "m/s"};
constexpr NumberRange kTargetSpeed{0.0, 100.0, "m/s"};
constexpr NumberRange kGpsNoise{0.0, 100.0, "m"};           // 1-sigma
constexpr NumberRange kGpsVelocityNoise{0.0, 10.0, "m/s"};  // 1-sigma
constexpr NumberRange kAcceleration{0.0, 50.0, "m/s^2"};
constexpr NumberRange kRadius{0.0, 10000.0, "m"};
constexpr NumberRange kSize{0.1, 10000.0, "m"};  // a no-fly box's sides, a cylinder's radius
constexpr NumberRange kHeading{-360.0, 360.0, "degrees"};
// Shot parameters (Table II), in the RT frame.
constexpr NumberRange kOffset{-1000.0, 1000.0, "m"};
constexpr NumberRange kPan{-360.0, 360.0, "degrees"};
constexpr NumberRange kTilt{-90.0, 90.0, "degrees"};
constexpr NumberRange kOrbitRadius{0.0, 1000.0, "m"};
constexpr NumberRange kAngularSpeed{-360.0, 360.0, "deg/s"};

template <typename E, typename F>
std::optional<E> read_enum(MapReader& r, const std::string& key, const std::optional<E>& fallback, F parse,
                           const char* choices) {
  const bool present = r.has(key);
  if (!present && fallback) {
    r.node(key);
    return fallback;
  }
  auto s = r.string(key);
  if (!s) return std::nullopt;
  auto v = parse(*s);
  if (!v) r.error(key, "'" + *s + "' is not one of: " + choices);
  return v;
}

class Loader {
 public:
  Loader(std::string file, Diagnostics& diags) : ctx_(std::move(file), diags) {}
  [[nodiscard]] const std::set<std::string>& keys_asked() const { return ctx_.keys_asked(); }

  std::optional<Mission> load(const YAML::Node& root) {
    MapReader top(ctx_, root, "");
    if (!top.valid()) return std::nullopt;
    Mission m;
    m.file = ctx_.file();
    if (auto v = top.number("cinefleet"); v && *v != 1.0)
      top.error("cinefleet", "unsupported format version (this is version 1)");
    read_mission_header(top, m);
    if (!read_origin(top, m)) {
      top.skip_rest();
      top.finish();
      return std::nullopt;  // without an origin no position can be resolved
    }
    frame_.emplace(m.origin);
    read_map(top, m);
    read_list(top, "drones", true, [&](MapReader& r) { read_drone(r, m); });
    read_list(top, "targets", false, [&](MapReader& r) { read_target(r, m); });
    read_list(top, "events", false, [&](MapReader& r) { read_event(r, m); });
    read_list(top, "shots", false, [&](MapReader& r) { read_shot(r, m); });
    return m;
  }

 private:
  void read_mission_header(MapReader& top, Mission& m) {
    const YAML::Node n = top.node("mission");
    if (!n.IsDefined()) {
      top.error_here("'mission' is required");
      return;
    }
    MapReader r(ctx_, n, "mission");
    m.id = r.string("id").value_or("");
    m.description = r.string_or("description", "").value_or("");
  }

  bool read_origin(MapReader& top, Mission& m) {
    const YAML::Node n = top.node("origin");
    if (!n.IsDefined()) {
      top.error_here("'origin' is required");
      return false;
    }
    MapReader r(ctx_, n, "origin");
    auto lat = r.number("lat", kLatitude);
    auto lon = r.number("lon", kLongitude);
    auto alt = r.number_or("alt", 0.0, kAltitude);
    if (!lat || !lon || !alt) return false;
    m.origin = {*lat, *lon, *alt};
    return true;
  }

  std::optional<Vec3> read_position(const YAML::Node& n, const std::string& path) {
    MapReader r(ctx_, n, path);
    if (!r.valid()) return std::nullopt;
    const bool local = r.has("x") || r.has("y") || r.has("z");
    const bool geo = r.has("lat") || r.has("lon") || r.has("alt");
    if (local && geo) {
      r.error_here("a position is either local {x, y, z} or geodetic {lat, lon, alt}, not both");
      r.node("x"), r.node("y"), r.node("z"), r.node("lat"), r.node("lon"), r.node("alt");
      return std::nullopt;
    }
    if (geo) {
      auto lat = r.number("lat", kLatitude);
      auto lon = r.number("lon", kLongitude);
      auto alt = r.number_or("alt", frame_->origin().alt, kAltitude);
      if (!lat || !lon || !alt) return std::nullopt;
      return frame_->to_enu({*lat, *lon, *alt});
    }
    auto x = r.number("x", kLocalHorizontal);
    auto y = r.number("y", kLocalHorizontal);
    auto z = r.number_or("z", 0.0, kLocalUp);
    if (!x || !y || !z) return std::nullopt;
    return Vec3(*x, *y, *z);
  }

  std::optional<Vec3> position_key(MapReader& r, const std::string& key, bool required) {
    const YAML::Node n = r.node(key);
    if (!n.IsDefined() || n.IsNull()) {
      if (required) r.error_here("'" + key + "' is required");
      return std::nullopt;
    }
    return read_position(n, r.child_path(key));
  }

  // A zone's outline on the ground: its polygon, or the polygon of a box or the regular 16-gon round a
  // cylinder (its sides touch the circle, so the zone holds all of the cylinder).
  std::vector<Vec3> zone_outline(MapReader& z) {
    const int given =
        static_cast<int>(z.has("polygon")) + static_cast<int>(z.has("box")) + static_cast<int>(z.has("cylinder"));
    if (given != 1) {
      z.error_here(given == 0 ? "one of 'polygon', 'box' or 'cylinder' is required"
                              : "give only one of 'polygon', 'box' or 'cylinder'");
      for (const char* key : {"polygon", "box", "cylinder"}) z.node(key);
      return {};
    }
    if (z.has("polygon")) {
      auto polygon = positions_key(z, "polygon", true).value_or(std::vector<Vec3>{});
      if (polygon.size() < 3) z.error("polygon", "a polygon needs at least 3 points");
      return polygon;
    }
    const bool box = z.has("box");
    MapReader shape(ctx_, z.node(box ? "box" : "cylinder"), z.child_path(box ? "box" : "cylinder"));
    if (!shape.valid()) return {};
    const auto center = position_key(shape, "center", true);
    std::vector<Vec3> out;
    if (box) {
      const auto length = shape.number("length", kSize);  // along its heading
      const auto width = shape.number("width", kSize);
      const double heading = deg2rad(shape.number_or("heading", 0.0, kHeading).value_or(0.0));
      if (!center || !length || !width) return {};
      const Vec3 along(std::cos(heading), std::sin(heading), 0.0), across(-along.y(), along.x(), 0.0);
      for (const auto& [u, v] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}}) {
        out.push_back(*center + 0.5 * (u * *length * along + v * *width * across));
      }
      return out;
    }
    const auto radius = shape.number("radius", kSize);
    if (!center || !radius) return {};
    constexpr int kSides = 16;
    const double corner = *radius / std::cos(kPi / kSides);
    for (int k = 0; k < kSides; ++k) {
      const double a = 2.0 * kPi * k / kSides;
      out.push_back(*center + corner * Vec3(std::cos(a), std::sin(a), 0.0));
    }
    return out;
  }

  std::optional<std::vector<Vec3>> positions_key(MapReader& r, const std::string& key, bool required) {
    const YAML::Node n = r.node(key);
    if (!n.IsDefined() || n.IsNull()) {
      if (required) r.error_here("'" + key + "' is required");
      return std::nullopt;
    }
    if (!n.IsSequence()) {
      r.error(key, "expected a list of positions");
      return std::nullopt;
    }
    std::vector<Vec3> out;
    bool ok = true;
    for (std::size_t i = 0; i < n.size(); ++i) {
      auto p = read_position(n[i], r.child_path(key) + "[" + std::to_string(i) + "]");
      if (p) out.push_back(*p);
      ok = ok && p.has_value();
    }
    if (!ok) return std::nullopt;
    return out;
  }

  template <typename F>
  void read_list(MapReader& top, const std::string& key, bool required, F item) {
    const YAML::Node n = top.node(key);
    if (!n.IsDefined() || n.IsNull()) {
      if (required) top.error_here("'" + key + "' is required");
      return;
    }
    if (!n.IsSequence()) {
      top.error(key, "expected a list");
      return;
    }
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string path = key + "[" + std::to_string(i) + "]";
      MapReader r(ctx_, n[i], path);
      if (r.valid()) item(r);
    }
  }

  void read_map(MapReader& top, Mission& m) {
    const YAML::Node n = top.node("map");
    if (!n.IsDefined() || n.IsNull()) return;
    MapReader r(ctx_, n, "map");
    if (!r.valid()) return;
    m.map.kml = r.string_or("kml", "").value_or("");
    if (!m.map.kml.empty()) {
      // Relative to the mission file's folder.
      const auto base = std::filesystem::path(ctx_.file()).parent_path();
      const auto kml =
          std::filesystem::path(m.map.kml).is_absolute() ? std::filesystem::path(m.map.kml) : base / m.map.kml;
      m.map.kml = kml.lexically_normal().string();
      if (!std::filesystem::exists(kml)) {
        r.error("kml", "file '" + kml.string() + "' not found");
      } else {
        // The KML's placemarks first; the mission's own entries add to them (and its geofence wins).
        std::ifstream in(kml);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (const auto parsed = parse_kml(text, m.map.kml, "map.kml", ctx_.diagnostics())) {
          add_kml_to_map(*parsed, *frame_, m.map);
        }
      }
    }
    if (auto g = positions_key(r, "geofence", false)) {
      m.map.geofence = *g;
      if (g->size() < 3) r.error("geofence", "a polygon needs at least 3 points");
    }
    const YAML::Node zones = r.node("no_fly_zones");
    if (zones.IsDefined() && !zones.IsNull()) {
      if (!zones.IsSequence()) r.error("no_fly_zones", "expected a list");
      for (std::size_t i = 0; zones.IsSequence() && i < zones.size(); ++i) {
        const std::string path = "map.no_fly_zones[" + std::to_string(i) + "]";
        MapReader z(ctx_, zones[i], path);
        if (!z.valid()) continue;
        NoFlyZone zone;
        zone.id = z.string("id").value_or("");
        zone.polygon = zone_outline(z);
        zone.floor = z.number_or("floor", 0.0, kLocalUp).value_or(0.0);
        zone.ceiling = z.number_or("ceiling", 1e9, kLocalUp).value_or(1e9);
        if (zone.ceiling <= zone.floor) z.error("ceiling", "must be above floor");
        m.map.no_fly_zones.push_back(zone);
      }
    }
    const YAML::Node sites = r.node("landing_sites");
    if (sites.IsDefined() && !sites.IsNull()) {
      if (!sites.IsSequence()) r.error("landing_sites", "expected a list");
      for (std::size_t i = 0; sites.IsSequence() && i < sites.size(); ++i) {
        MapReader s(ctx_, sites[i], "map.landing_sites[" + std::to_string(i) + "]");
        if (!s.valid()) continue;
        LandingSite site;
        site.id = s.string("id").value_or("");
        site.position = position_key(s, "position", true).value_or(Vec3::Zero());
        m.map.landing_sites.push_back(site);
      }
    }
  }

  void read_drone(MapReader& r, Mission& m) {
    DroneSpec d;
    d.line = r.line();
    d.id = r.string("id").value_or("");
    d.lines["id"] = r.line_of("id");
    d.home = position_key(r, "home", true).value_or(Vec3::Zero());
    d.lines["home"] = r.line_of("home");
    d.endurance = r.number_or("endurance", 1200.0, kTime).value_or(1200.0);
    d.lines["endurance"] = r.line_of("endurance");
    d.battery = r.number_or("battery", 1.0, kCharge).value_or(1.0);
    d.lines["battery"] = r.line_of("battery");
    d.max_speed = r.number_or("max_speed", 5.0, kDroneSpeed).value_or(5.0);
    d.lines["max_speed"] = r.line_of("max_speed");
    const YAML::Node sim = r.node("sim");
    if (sim.IsDefined() && !sim.IsNull()) {
      MapReader s(ctx_, sim, r.child_path("sim"));
      d.gps_noise = s.number_or("gps_noise", 0.02, kGpsNoise).value_or(0.02);
      d.lines["sim.gps_noise"] = s.line_of("gps_noise");
      read_faults(s, d);
    }
    m.drones.push_back(d);
  }

  // Each entry of the optional list `key` of `s`, a map, read by `read`; anything but a list is an error.
  template <typename ReadEntry>
  void for_each_map(MapReader& s, const std::string& key, const std::string& expected, ReadEntry&& read) {
    const YAML::Node list = s.node(key);
    if (!list.IsDefined() || list.IsNull()) return;
    if (!list.IsSequence()) {
      s.error(key, "expected a list of " + expected);
      return;
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      MapReader entry(ctx_, list[i], s.child_path(key) + "[" + std::to_string(i) + "]");
      if (entry.valid()) read(entry);
    }
  }

  void read_faults(MapReader& s, DroneSpec& d) {
    // The faults that last a while, by key: seconds without a fix, refusing to arm, without the autopilot.
    static const std::vector<std::pair<std::string, SimFault::Kind>> kSpans{
        {"gps_loss", SimFault::Kind::GpsLoss},
        {"arming_refused", SimFault::Kind::ArmingRefused},
        {"autopilot_link_loss", SimFault::Kind::AutopilotLinkLoss}};
    const std::string expected = "{at, battery}, {at, gps_loss}, {at, arming_refused} or {at, autopilot_link_loss}";
    for_each_map(s, "faults", expected, [&](MapReader& f) {
      SimFault fault;
      fault.at = f.number("at", kTime).value_or(0.0);
      std::vector<std::string> given;
      if (f.has("battery")) given.emplace_back("battery");
      for (const auto& [key, kind] : kSpans) {
        if (f.has(key)) given.push_back(key);
      }
      if (given.size() != 1) {
        f.error_here("a fault is one of " + expected +
                     " (battery: the charge it drops to; the others: seconds the fault lasts)");
        return;
      }
      if (given[0] == "battery") {
        fault.kind = SimFault::Kind::BatteryDrop;
        fault.battery = f.number_or("battery", 0.0, kCharge).value_or(0.0);
      } else {
        for (const auto& [key, kind] : kSpans) {
          if (key == given[0]) fault.kind = kind;
        }
        fault.duration = f.number_or(given[0], 0.0, kTime).value_or(0.0);
        if (fault.duration <= 0.0) f.error(given[0], "must be > 0 seconds");
      }
      d.faults.push_back(fault);
    });
  }

  void read_target(MapReader& r, Mission& m) {
    TargetSpec t;
    t.line = r.line();
    t.id = r.string("id").value_or("");
    t.lines["id"] = r.line_of("id");
    const auto source = r.string_or("source", "gps").value_or("gps");
    if (source == "gps") {
      t.source = TargetSource::Gps;
    } else if (source == "visual") {
      t.source = TargetSource::Visual;
    } else if (source == "gps+visual") {
      t.source = TargetSource::GpsVisual;
    } else {
      r.error("source", "'" + source + "' is not one of: gps, visual, gps+visual");
    }
    const YAML::Node sim = r.node("sim");
    if (sim.IsDefined() && !sim.IsNull()) {
      MapReader s(ctx_, sim, r.child_path("sim"));
      if (!s.valid()) return;
      t.has_sim = true;
      if (const auto track = s.string_or("track", ""); track && !track->empty()) {
        // Relative to the mission file, as a user moving the two together expects.
        const std::filesystem::path file = std::filesystem::path(ctx_.file()).parent_path() / *track;
        t.track_file = file.lexically_normal().string();
        t.lines["sim.track"] = s.line_of("track");
        if (!std::filesystem::is_regular_file(file)) {
          s.error("track", "cannot read the track file '" + t.track_file + "'");
        } else {
          t.track = read_track_csv(t.track_file, *frame_, s.child_path("track"), ctx_.diagnostics());
        }
      }
      t.route = positions_key(s, "route", t.track_file.empty()).value_or(std::vector<Vec3>{});
      t.lines["sim.route"] = s.line_of("route");
      t.speed = s.number_or("speed", 0.0, kTargetSpeed).value_or(0.0);
      t.lines["sim.speed"] = s.line_of("speed");
      if (s.has("turn_radius")) t.turn_radius = s.number("turn_radius", kRadius);
      t.acceleration = s.number_or("acceleration", 0.0, kAcceleration).value_or(0.0);
      t.gps_noise = s.number_or("gps_noise", 1.0, kGpsNoise).value_or(1.0);
      t.lines["sim.gps_noise"] = s.line_of("gps_noise");
      t.gps_velocity_noise = s.number_or("gps_velocity_noise", 0.1, kGpsVelocityNoise).value_or(0.1);
      read_hidden(s, t);
      const YAML::Node start = s.node("start");
      if (start.IsDefined() && !start.IsNull()) {
        MapReader st(ctx_, start, s.child_path("start"));
        t.start_event = st.string("event").value_or("");
        t.lines["sim.start.event"] = st.line_of("event");
      }
    }
    m.targets.push_back(t);
  }

  void read_hidden(MapReader& s, TargetSpec& t) {
    for_each_map(s, "hidden", "{after, for}", [&](MapReader& h) {
      HiddenInterval w;
      w.after = h.number("after", kTime).value_or(0.0);
      w.duration = h.number("for", kTime).value_or(0.0);
      if (w.duration <= 0.0) h.error("for", "must be > 0 seconds");
      t.hidden.push_back(w);
    });
  }

  void read_event(MapReader& r, Mission& m) {
    EventSpec e;
    e.line = r.line();
    e.id = r.string("id").value_or("");
    e.lines["id"] = r.line_of("id");
    e.expected_at = r.number_or("expected_at", 0.0, kTime).value_or(0.0);
    e.lines["expected_at"] = r.line_of("expected_at");
    const auto trigger = r.string_or("trigger", "manual").value_or("manual");
    if (trigger != "manual" && trigger != "auto") r.error("trigger", "'" + trigger + "' is not one of: manual, auto");
    e.automatic = trigger == "auto";
    const YAML::Node when = r.node("when");
    if (when.IsDefined() && !when.IsNull()) {
      if (!e.automatic) r.error("when", "only events with trigger auto have a 'when'");
      MapReader w(ctx_, when, r.child_path("when"));
      e.when_target = w.string("target").value_or("");
      e.lines["when.target"] = w.line_of("target");
      e.when_point = position_key(w, "reaches", true).value_or(Vec3::Zero());
      e.when_radius = w.number_or("radius", 5.0, kRadius).value_or(5.0);
      e.lines["when.radius"] = w.line_of("radius");
    } else if (e.automatic) {
      r.error_here("'when' is required for trigger auto");
    }
    m.events.push_back(e);
  }

  void read_shot(MapReader& r, Mission& m) {
    ShotSpec s;
    s.line = r.line();
    s.id = r.string("id").value_or("");
    s.lines["id"] = r.line_of("id");
    s.type = read_enum<ShotType>(r, "type", std::nullopt, shot_type_from_string,
                                 "static, fly-through, elevator, chase, lead, flyby, lateral, establish, orbit")
                 .value_or(ShotType::Static);
    const bool type_ok = r.has("type") && shot_type_from_string(r.node("type").Scalar()).has_value();
    s.framing =
        read_enum<Framing>(r, "framing", Framing::Medium, framing_from_string,
                           "extreme-long, very-long, long, medium, medium-close-up, close-up, over-the-shoulder")
            .value_or(Framing::Medium);
    s.duration = r.number("duration", kTime).value_or(0.0);
    s.lines["duration"] = r.line_of("duration");
    s.drone = r.string_or("drone", "").value_or("");
    s.lines["drone"] = r.line_of("drone");
    read_start(r, s);
    read_rt(r, s);
    read_st(r, s);
    if (type_ok)
      read_params(r, s);
    else
      r.node("params");
    m.shots.push_back(s);
  }

  void read_start(MapReader& r, ShotSpec& s) {
    const YAML::Node n = r.node("start");
    if (!n.IsDefined() || n.IsNull()) {
      r.error_here("'start' is required ({event: ID} or {after: SHOT})");
      return;
    }
    MapReader st(ctx_, n, r.child_path("start"));
    if (!st.valid()) return;
    const bool has_event = st.has("event");
    const bool has_after = st.has("after");
    s.lines["start"] = st.line();
    if (has_event == has_after) {
      st.error_here("exactly one of 'event' and 'after' is required");
      st.node("event"), st.node("after"), st.node("delay");
      return;
    }
    if (has_event) {
      s.start_event = st.string("event").value_or("");
      s.lines["start.event"] = st.line_of("event");
      s.start_delay = st.number_or("delay", 0.0, kTime).value_or(0.0);
      s.lines["start.delay"] = st.line_of("delay");
    } else {
      s.after = st.string("after").value_or("");
      s.lines["start.after"] = st.line_of("after");
      if (st.has("delay")) st.error("delay", "only a shot started by an event has a delay");
      st.node("delay");
    }
  }

  void read_rt(MapReader& r, ShotSpec& s) {
    const YAML::Node n = r.node("rt");
    if (!n.IsDefined() || n.IsNull()) {
      r.error_here("'rt' is required");
      return;
    }
    MapReader rt(ctx_, n, r.child_path("rt"));
    if (!rt.valid()) return;
    s.lines["rt"] = rt.line();
    s.rt_mode =
        read_enum<RtMode>(rt, "mode", std::nullopt, rt_mode_from_string, "virtual-traj, virtual-path, actual-target")
            .value_or(RtMode::VirtualTraj);
    s.lines["rt.mode"] = rt.line_of("mode");
    s.lines["rt.path"] = rt.line_of("path");
    s.rt_path = positions_key(rt, "path", false).value_or(std::vector<Vec3>{});
    s.rt_path_given = rt.has("path");
    s.rt_speed = rt.number_or("speed", 0.0, kDroneSpeed).value_or(0.0);
    s.lines["rt.speed"] = rt.line_of("speed");
    s.rt_speed_given = rt.has("speed");
    s.rt_target = rt.string_or("target", "").value_or("");
    s.lines["rt.target"] = rt.line_of("target");
    s.rt_heading_deg = rt.number_or("heading", 0.0, kHeading).value_or(0.0);
    s.rt_heading_given = rt.has("heading");
  }

  void read_st(MapReader& r, ShotSpec& s) {
    const YAML::Node n = r.node("st");
    if (!n.IsDefined() || n.IsNull()) {
      r.error_here("'st' is required");
      return;
    }
    MapReader st(ctx_, n, r.child_path("st"));
    if (!st.valid()) return;
    s.lines["st"] = st.line();
    s.st_type =
        read_enum<StType>(st, "type", std::nullopt, st_type_from_string, "none, virtual, real").value_or(StType::None);
    s.lines["st.type"] = st.line_of("type");
    s.st_target = st.string_or("target", "").value_or("");
    s.lines["st.target"] = st.line_of("target");
  }

  void read_params(MapReader& r, ShotSpec& s);

  YamlContext ctx_;
  std::optional<LocalFrame> frame_;
};

struct ParamKey {
  const char* name;
  double ShotParams::*field;
  NumberRange range;
};
constexpr ParamKey kParamKeys[] = {{"pan_s", &ShotParams::pan_s, kPan},
                                   {"tilt_s", &ShotParams::tilt_s, kTilt},
                                   {"pan_e", &ShotParams::pan_e, kPan},
                                   {"tilt_e", &ShotParams::tilt_e, kTilt},
                                   {"z_0", &ShotParams::z_0, kOffset},
                                   {"z_s", &ShotParams::z_s, kOffset},
                                   {"z_e", &ShotParams::z_e, kOffset},
                                   {"x_s", &ShotParams::x_s, kOffset},
                                   {"x_e", &ShotParams::x_e, kOffset},
                                   {"y_0", &ShotParams::y_0, kOffset},
                                   {"r_0", &ShotParams::r_0, kOrbitRadius},
                                   {"azimuth_s", &ShotParams::azimuth_s, kPan},
                                   {"angular_speed", &ShotParams::angular_speed, kAngularSpeed}};

// Required keys per shot type (mission-format.md); static needs pan/tilt only with st none.
std::vector<std::string> required_params(ShotType t, StType st) {
  switch (t) {
    case ShotType::Static:
      if (st == StType::None) return {"z_0", "pan_s", "tilt_s", "pan_e", "tilt_e"};
      return {"z_0"};
    case ShotType::FlyThrough:
      return {"z_0", "pan_s", "tilt_s", "pan_e", "tilt_e"};
    case ShotType::Elevator:
      return {"z_s", "z_e"};
    case ShotType::Chase:
    case ShotType::Lead:
      return {"x_s", "x_e", "z_0"};
    case ShotType::Flyby:
      return {"x_s", "x_e", "y_0", "z_0"};
    case ShotType::Lateral:
      return {"y_0", "z_0"};
    case ShotType::Establish:
      return {"x_s", "x_e", "z_s", "z_e"};
    case ShotType::Orbit:
      return {"r_0", "azimuth_s", "angular_speed", "z_0"};
  }
  return {};
}

std::vector<std::string> allowed_params(ShotType t) {
  if (t == ShotType::Static) return {"z_0", "pan_s", "tilt_s", "pan_e", "tilt_e"};
  return required_params(t, StType::None);
}

void Loader::read_params(MapReader& r, ShotSpec& s) {
  const YAML::Node n = r.node("params");
  if (!n.IsDefined() || n.IsNull()) {
    r.error_here(std::string("'params' is required for ") + to_string(s.type) + " shots");
    return;
  }
  MapReader p(ctx_, n, r.child_path("params"));
  if (!p.valid()) return;
  const auto allowed = allowed_params(s.type);
  for (const auto& key : required_params(s.type, s.st_type)) {
    if (!p.has(key)) p.error_here("'" + key + "' is required for " + to_string(s.type) + " shots");
  }
  for (const auto& pk : kParamKeys) {
    const bool is_allowed = std::find(allowed.begin(), allowed.end(), pk.name) != allowed.end();
    if (!p.has(pk.name)) continue;
    if (!is_allowed) {
      p.node(pk.name);
      p.error(pk.name, std::string("not a parameter of ") + to_string(s.type) + " shots");
      continue;
    }
    if (auto v = p.number(pk.name, pk.range)) s.params.*(pk.field) = *v;
    s.lines[std::string("params.") + pk.name] = p.line_of(pk.name);
  }
}

MissionLoad finish_load(Loader& loader, const YAML::Node& root, Diagnostics& diags) {
  MissionLoad out;
  auto m = loader.load(root);
  if (m && diags.empty()) check_mission_rules(*m, diags);
  out.diagnostics = diags;
  if (m && diags.empty()) out.mission = std::move(m);
  out.keys_asked = loader.keys_asked();
  return out;
}

}  // namespace

MissionLoad load_mission_text(const std::string& text, const std::string& file_name) {
  Diagnostics diags;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    diags.push_back({file_name, e.mark.line + 1, "(syntax)", e.msg});
    return {std::nullopt, diags};
  }
  Loader loader(file_name, diags);
  return finish_load(loader, root, diags);
}

MissionLoad load_mission_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return {std::nullopt, {{path, 0, "(file)", "cannot be read"}}};
  std::stringstream ss;
  ss << in.rdbuf();
  if (is_mission_xml(path)) return load_mission_xml_text(ss.str(), path, XmlImportOptions{});
  return load_mission_text(ss.str(), path);
}

MissionLoad load_mission_xml_text(const std::string& xml, const std::string& path, const XmlImportOptions& options) {
  XmlImport imported = import_multidrone_xml(xml, path, options);
  if (!imported.yaml) return {std::nullopt, imported.diagnostics};
  // Problems of the converted mission name the XML, marked as imported (their lines are the YAML's,
  // as `cinefleet import` prints it).
  return load_mission_text(*imported.yaml, path + " (as imported)");
}

Result<Mission> load_valid_mission(const std::string& path) {
  auto load = load_mission_file(path);
  if (load.mission) return std::move(*load.mission);
  std::string msg = "mission " + path + " is invalid:";
  for (const auto& d : load.diagnostics) msg += "\n  " + d.str();
  return make_error(msg);
}

}  // namespace cf
