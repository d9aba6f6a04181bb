#include "cf/common/mission/mission_xml_import.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cf/common/geodesy.hpp"
#include "cf/common/mission/kml_map.hpp"

namespace cf {
namespace {

using nlohmann::json;
using tinyxml2::XMLElement;

struct RtPoint {
  std::optional<GeoPoint> geo;
  Vec2 xy = Vec2::Zero();
  double time = 0.0;
};

struct Role {
  std::string name;  // the shooting type, e.g. LATERAL
  std::string framing;
  std::string identifier;  // NONE, VIRTUAL, GPS, VISUAL, VISUAL_GPS, STATIC
  json identifier_params = json::object();
  json params = json::object();
  int line = 0;
  std::string path;
};

struct Action {
  std::string name;
  double duration = 0.0;
  double speed_kmh = 0.0;
  std::vector<RtPoint> rt;
  std::optional<RtPoint> formation_origin;
  std::vector<Role> roles;
  std::vector<KmlMap> maps;
  std::optional<GeoPoint> map_centre;
  int line = 0;
  std::string path;
};

struct Sequence {
  std::string name;
  std::vector<Action> actions;
};

class Importer {
 public:
  Importer(std::string file, const XmlImportOptions& o, XmlImport& out) : file_(std::move(file)), o_(o), out_(out) {}

  void run(const std::string& xml) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
      error(doc.ErrorLineNum(), "mission", std::string("not valid XML: ") + doc.ErrorStr());
      return;
    }
    const XMLElement* m = doc.RootElement();
    if (m == nullptr || std::string(m->Name()) != "mission") {
      error(m != nullptr ? m->GetLineNum() : 1, "mission", "the root element is not <mission>");
      return;
    }
    read_mission(m);
    if (!out_.diagnostics.empty()) return;
    if (!resolve_origin()) return;
    out_.yaml = emit();
  }

 private:
  // ---- reading ----
  void error(int line, const std::string& path, const std::string& message) {
    out_.diagnostics.push_back({file_, line, path, message});
  }
  void note(const std::string& s) {
    if (std::find(out_.notes.begin(), out_.notes.end(), s) == out_.notes.end()) out_.notes.push_back(s);
  }

  static std::string text(const XMLElement* e, const char* child) {
    const XMLElement* c = e->FirstChildElement(child);
    return c != nullptr && c->GetText() != nullptr ? c->GetText() : "";
  }

  // A number as the dashboard wrote it: some files have a decimal comma ("-18,575621").
  std::optional<double> number(const XMLElement* e, const char* child, const std::string& path) {
    std::string s = text(e, child);
    if (s.empty()) return std::nullopt;
    if (s.find(',') != std::string::npos && s.find('.') == std::string::npos) {
      std::replace(s.begin(), s.end(), ',', '.');
      note("decimal commas read as decimal points (e.g. '" + text(e, child) + "' at line " +
           std::to_string(e->GetLineNum()) + ")");
    }
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) {
      const XMLElement* c = e->FirstChildElement(child);
      error(c->GetLineNum(), path + "." + child, "'" + text(e, child) + "' is not a number");
      return std::nullopt;
    }
    return v;
  }

  std::optional<RtPoint> point(const XMLElement* e, const std::string& path) {
    RtPoint p;
    const auto lat = number(e, "latitude", path);
    const auto lon = number(e, "longitude", path);
    if (lat && lon) {
      p.geo = GeoPoint{*lat, *lon, 0.0};
    } else {
      const auto x = number(e, "x", path);
      const auto y = number(e, "y", path);
      if (!x || !y) {
        error(e->GetLineNum(), path, "a point needs latitude and longitude, or x and y");
        return std::nullopt;
      }
      p.xy = Vec2(*x, *y);
    }
    p.time = number(e, "time", path).value_or(0.0);
    return p;
  }

  json parse_json(const XMLElement* e, const char* child, const std::string& path) {
    const std::string s = text(e, child);
    if (s.empty()) return json::object();
    try {
      json j = json::parse(s);
      return j.is_object() ? j : json::object();
    } catch (const json::exception&) {
      const XMLElement* c = e->FirstChildElement(child);
      error(c->GetLineNum(), path + "." + child, "not valid JSON");
      return json::object();
    }
  }

  void read_mission(const XMLElement* m) {
    event_ = m->Attribute("eventRef") != nullptr ? m->Attribute("eventRef") : "";
    if (event_.empty()) error(m->GetLineNum(), "mission", "eventRef (the mission's event) is missing");
    id_ = text(m, "name");
    if (const XMLElement* team = m->FirstChildElement("droneTeam")) {
      if (const XMLElement* drones = team->FirstChildElement("drones")) {
        for (const XMLElement* d = drones->FirstChildElement("drone"); d; d = d->NextSiblingElement("drone")) {
          const json meta = parse_json(d, "metadata", "droneTeam.drones.drone");
          team_.push_back(meta.contains("drone_id") && meta["drone_id"].is_number_integer()
                              ? "drone" + std::to_string(meta["drone_id"].get<int>())
                              : "drone" + std::to_string(team_.size() + 1));
        }
        std::sort(team_.begin(), team_.end());
      }
    }
    const XMLElement* seqs = m->FirstChildElement("shootingActionSequences");
    int si = 0;
    for (const XMLElement* s = seqs ? seqs->FirstChildElement("shootingActionSequence") : nullptr; s;
         s = s->NextSiblingElement("shootingActionSequence"), ++si) {
      Sequence seq;
      seq.name = text(s, "name");
      const std::string spath = "shootingActionSequences[" + std::to_string(si) + "]";
      const XMLElement* acts = s->FirstChildElement("shootingActions");
      int ai = 0;
      for (const XMLElement* a = acts ? acts->FirstChildElement("shootingAction") : nullptr; a;
           a = a->NextSiblingElement("shootingAction"), ++ai) {
        read_action(a, spath + ".shootingActions[" + std::to_string(ai) + "]", seq);
      }
      if (seq.actions.empty()) error(s->GetLineNum(), spath, "a sequence without shooting actions");
      sequences_.push_back(std::move(seq));
    }
    if (sequences_.empty()) error(m->GetLineNum(), "mission", "no shootingActionSequence");
  }

  void read_action(const XMLElement* a, const std::string& path, Sequence& seq) {
    Action act;
    act.line = a->GetLineNum();
    act.path = path;
    act.name = text(a, "name");
    const auto duration = number(a, "duration", path);
    if (!duration || *duration <= 0) {
      error(act.line, path + ".duration", "a shooting action needs a duration > 0 s (the XML's event has none)");
    }
    act.duration = duration.value_or(0.0);
    act.speed_kmh = number(a, "formationSpeed", path).value_or(0.0);
    if (const XMLElement* rt = a->FirstChildElement("RTTrajectory")) {
      for (const XMLElement* p = rt->FirstChildElement("RTTrajectoryPoint"); p;
           p = p->NextSiblingElement("RTTrajectoryPoint")) {
        if (auto pt = point(p, path + ".RTTrajectory")) act.rt.push_back(*pt);
      }
    }
    if (act.rt.empty()) error(act.line, path + ".RTTrajectory", "at least one RTTrajectoryPoint is needed");
    if (const XMLElement* f = a->FirstChildElement("originOfFormation")) act.formation_origin = point(f, path);
    if (const XMLElement* maps = a->FirstChildElement("Maps")) {
      for (const XMLElement* mp = maps->FirstChildElement("Map"); mp; mp = mp->NextSiblingElement("Map")) {
        const json d = parse_json(mp, "description", path + ".Maps.Map");
        if (d.contains("lat") && d.contains("lon") && d["lat"].is_number() && d["lon"].is_number()) {
          act.map_centre = GeoPoint{d["lat"].get<double>(), d["lon"].get<double>(), 0.0};
        }
        if (d.contains("KML") && d["KML"].is_string()) {
          if (auto kml = parse_kml(d["KML"].get<std::string>(),
                                   file_ + " (Map at line " + std::to_string(mp->GetLineNum()) + ")",
                                   path + ".Maps.Map", out_.diagnostics)) {
            act.maps.push_back(std::move(*kml));
          }
        }
      }
    }
    const XMLElement* roles = a->FirstChildElement("shootingRoles");
    int ri = 0;
    for (const XMLElement* r = roles ? roles->FirstChildElement("shootingRole") : nullptr; r;
         r = r->NextSiblingElement("shootingRole"), ++ri) {
      Role role;
      role.line = r->GetLineNum();
      role.path = path + ".shootingRoles[" + std::to_string(ri) + "]";
      role.name = text(r, "name");
      role.framing = text(r, "framingTypeName");
      if (const XMLElement* ti = r->FirstChildElement("targetIdentifier")) role.identifier = text(ti, "name");
      role.identifier_params = parse_json(r, "targetIdentifierParams", role.path);
      role.params = parse_json(r, "params", role.path);
      act.roles.push_back(std::move(role));
    }
    if (act.roles.empty()) error(act.line, path + ".shootingRoles", "a shooting action without shooting roles");
    seq.actions.push_back(std::move(act));
  }

  // The original took the first geodetic point as the origin when none was configured; files with only
  // x/y points were relative to the controller's configured origin, which the XML does not hold: the
  // embedded map's centre stands in for it.
  bool resolve_origin() {
    for (const auto& s : sequences_) {
      for (const auto& a : s.actions) {
        for (const auto& p : a.rt) {
          if (p.geo) {
            origin_ = *p.geo;
            return true;
          }
        }
      }
    }
    for (const auto& s : sequences_) {
      for (const auto& a : s.actions) {
        if (a.map_centre) {
          origin_ = *a.map_centre;
          note("the RT points are x/y only: their origin is taken to be the embedded map's centre (" +
               fixed(origin_.lat, 6) + ", " + fixed(origin_.lon, 6) + ")");
          return true;
        }
      }
    }
    error(1, "mission", "no geodetic point and no map centre: the mission cannot be placed on Earth");
    return false;
  }

  // ---- writing ----
  static std::string fixed(double v, int digits = 2) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    std::string out = s.str();
    if (out.find('.') != std::string::npos) {
      out.erase(out.find_last_not_of('0') + 1);
      if (out.back() == '.') out.pop_back();
    }
    return out == "-0" ? "0" : out;
  }
  static std::string xy(const Vec2& p) { return "{x: " + fixed(p.x()) + ", y: " + fixed(p.y()) + "}"; }
  static std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }

  Vec2 local(const RtPoint& p) const {
    if (!p.geo) return p.xy;
    return LocalFrame(origin_).to_enu(*p.geo).head<2>();
  }
  // The action's RT path, moved by the formation's displacement from the RT (originOfFormation).
  std::vector<Vec2> rt_path(const Action& a) const {
    Vec2 shift = Vec2::Zero();
    if (a.formation_origin) shift = local(*a.formation_origin) - local(a.rt.front());
    std::vector<Vec2> out;
    for (const auto& p : a.rt) {
      const Vec2 q = local(p) + shift;
      if (out.empty() || (q - out.back()).norm() > 1e-3) out.push_back(q);
    }
    return out;
  }
  // The dashboard's formationSpeed is km/h; the original converted it to whole m/s.
  double speed_ms(const Action& a) {
    const double speed = a.speed_kmh / 3.6;
    if (a.speed_kmh > 0 && std::fabs(speed - std::trunc(speed)) > 1e-9) {
      note("formationSpeed is km/h: " + fixed(a.speed_kmh, 3) + " km/h = " + fixed(speed, 3) +
           " m/s (the original truncated it to " + fixed(std::trunc(speed), 0) + " m/s)");
    }
    return speed;
  }
  static double path_length(const std::vector<Vec2>& p) {
    double l = 0;
    for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
    return l;
  }

  static std::string shot_type(const std::string& role) {
    static const std::map<std::string, std::string> types{{"STATIC", "static"},       {"FLY_THROUGH", "fly-through"},
                                                          {"ESTABLISH", "establish"}, {"CHASE", "chase"},
                                                          {"LEAD", "lead"},           {"FLYBY", "flyby"},
                                                          {"LATERAL", "lateral"},     {"ELEVATOR", "elevator"},
                                                          {"ORBIT", "orbit"}};
    const auto it = types.find(role);
    return it == types.end() ? "" : it->second;
  }
  static std::string framing(const std::string& f) {
    static const std::map<std::string, std::string> framings{{"FRAMING_TYPE_ELS", "extreme-long"},
                                                             {"FRAMING_TYPE_VLS", "very-long"},
                                                             {"FRAMING_TYPE_LS", "long"},
                                                             {"FRAMING_TYPE_MS", "medium"},
                                                             {"FRAMING_TYPE_MCU", "medium-close-up"},
                                                             {"FRAMING_TYPE_CU", "close-up"},
                                                             {"FRAMING_TYPE_OTS", "over-the-shoulder"}};
    const auto it = framings.find(f);
    return it == framings.end() ? "" : it->second;
  }
  static std::optional<int> target_id(const json& tip) {
    if (tip.contains("ID") && tip["ID"].is_number()) return static_cast<int>(tip["ID"].get<double>());
    return std::nullopt;
  }
  static int rt_mode(const json& tip) {
    return tip.contains("rt_mode") && tip["rt_mode"].is_number_integer() ? tip["rt_mode"].get<int>() : 0;
  }

  struct RtChoice {
    int mode = 0;
    std::optional<int> target;
  };
  // The original gives one RT per action: the last role with an rt_mode above 0 sets it.
  RtChoice action_rt(const Action& a) {
    RtChoice c;
    for (const auto& r : a.roles) {
      const int m = rt_mode(r.identifier_params);
      if (m > 0) {
        c.mode = m;
        c.target = target_id(r.identifier_params);
      }
    }
    if (c.mode > 0 && !c.target) {
      note(a.path + ": rt_mode " + std::to_string(c.mode) + " without a target ID: flown as virtual-traj");
      c.mode = 0;
    }
    return c;
  }

  // Which targets exist, and how each is sensed (by every role that films it).
  void collect_targets() {
    for (const auto& s : sequences_) {
      for (const auto& a : s.actions) {
        const RtChoice rt = action_rt(a);
        if (rt.mode > 0) targets_.try_emplace(*rt.target);  // an RT target, even if no role films it
        for (const auto& r : a.roles) {
          if (r.identifier != "GPS" && r.identifier != "VISUAL" && r.identifier != "VISUAL_GPS") continue;
          const int id = target_id(r.identifier_params).value_or(rt.target.value_or(1));
          auto& t = targets_[id];
          t.gps = t.gps || r.identifier != "VISUAL";
          t.visual = t.visual || r.identifier != "GPS";
        }
      }
    }
  }

  std::string emit() {
    collect_targets();
    std::ostringstream y;
    y << "# Imported by `cinefleet import` from " << std::filesystem::path(file_).filename().string()
      << " (MultiDrone dashboard XML).\n";
    // Notes are added while writing the shots; the header is assembled at the end.
    std::ostringstream body;
    const std::string mission_id = id_.empty() ? std::filesystem::path(file_).stem().string() : id_;
    body << "cinefleet: 1\n";
    body << "mission: {id: " << quoted(mission_id)
         << ", description: " << quoted("imported from " + std::filesystem::path(file_).filename().string()) << "}\n";
    body << "origin: {lat: " << fixed(origin_.lat, 7) << ", lon: " << fixed(origin_.lon, 7) << ", alt: 0}\n";
    emit_map_and_drones(body);
    emit_targets(body);
    body << "events:\n  - {id: " << quoted(event_) << ", expected_at: " << fixed(expected_at())
         << ", trigger: manual}\n";
    body << "shots:\n";
    emit_shots(body);
    for (const auto& n : out_.notes) y << "# note: " << n << "\n";
    y << body.str();
    return y.str();
  }

  // The event's planning estimate: the XML has none. Long enough for every drone to take off and reach
  // the farthest first shot from the nearest home at 4 m/s (with 15 s to spare for the shots' offsets),
  // in tens of seconds, and never below --expected-at (default 60 s).
  double expected_at() {
    double farthest = 0.0;
    for (const auto& s : sequences_) {
      const Vec2 start = rt_path(s.actions.front()).front();
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& h : homes_) nearest = std::min(nearest, (start - h).norm());
      if (std::isfinite(nearest)) farthest = std::max(farthest, nearest);
    }
    const double needed = 10.0 * std::ceil((5.0 + farthest / 4.0 + 15.0) / 10.0);
    if (needed > o_.expected_at) {
      note("the event is expected at " + fixed(needed) + " s (not " + fixed(o_.expected_at) +
           "): a drone needs that long to reach the farthest first shot");
      return needed;
    }
    return o_.expected_at;
  }

  void emit_map_and_drones(std::ostringstream& y) {
    MapSpec map;
    const LocalFrame frame(origin_);
    std::vector<Vec2> bases;
    for (const auto& s : sequences_) {
      for (const auto& a : s.actions) {
        for (const auto& k : a.maps) {
          for (const auto& p : k.placemarks) {
            if (p.code == KmlCode::TakeOffLanding && p.geometry == KmlGeometry::Point) {
              bases.push_back(frame.to_enu(p.points.front()).head<2>());
            }
          }
          KmlMap rest = k;
          rest.placemarks.erase(std::remove_if(rest.placemarks.begin(), rest.placemarks.end(),
                                               [](const KmlPlacemark& p) { return p.code == KmlCode::TakeOffLanding; }),
                                rest.placemarks.end());
          add_kml_to_map(rest, frame, map);
        }
      }
    }
    if (!map.geofence.empty() || !map.no_fly_zones.empty() || !map.landing_sites.empty()) {
      y << "map:\n";
      if (!map.geofence.empty()) {
        y << "  geofence: [";
        for (std::size_t i = 0; i < map.geofence.size(); ++i) y << (i ? ", " : "") << xy(map.geofence[i].head<2>());
        y << "]\n";
      }
      if (!map.no_fly_zones.empty()) {
        y << "  no_fly_zones:\n";
        for (const auto& z : map.no_fly_zones) {
          y << "    - {id: " << z.id << ", polygon: [";
          for (std::size_t i = 0; i < z.polygon.size(); ++i) y << (i ? ", " : "") << xy(z.polygon[i].head<2>());
          y << "]}\n";
        }
      }
      if (!map.landing_sites.empty()) {
        y << "  landing_sites:\n";
        for (const auto& l : map.landing_sites)
          y << "    - {id: " << l.id << ", position: " << xy(l.position.head<2>()) << "}\n";
      }
    }
    // As many drones as the team has, and at least as many as the sequences fly at once.
    std::size_t needed = 0;
    for (const auto& s : sequences_) {
      std::size_t most = 0;
      for (const auto& a : s.actions) most = std::max(most, a.roles.size());
      needed += most;
    }
    std::vector<std::string> names = team_;
    for (std::size_t i = names.size(); i < needed; ++i) {
      std::string name;
      for (int k = static_cast<int>(i) + 1;; ++k) {
        name = "drone" + std::to_string(k);
        if (std::find(names.begin(), names.end(), name) == names.end()) break;
      }
      names.push_back(name);
    }
    if (names.size() > team_.size() && !team_.empty()) {
      note("the drone team has " + std::to_string(team_.size()) + " drones, the sequences fly " +
           std::to_string(needed) + " at once: drones added");
    }
    Vec2 first = o_.home ? *o_.home : local(sequences_.front().actions.front().rt.front()) + Vec2(0, -20);
    if (!o_.home && bases.empty()) {
      note(
          "the XML has no drone homes: they stand 8 m apart from 20 m south of the first RT point "
          "(cinefleet import --home X,Y moves them)");
    }
    y << "drones:\n";
    for (std::size_t i = 0; i < names.size(); ++i) {
      const Vec2 home = !o_.home && i < bases.size() ? bases[i] : first + Vec2(8.0 * static_cast<double>(i), 0.0);
      homes_.push_back(home);
      y << "  - {id: " << names[i] << ", home: " << xy(home)
        << (o_.endurance > 0 ? ", endurance: " + fixed(o_.endurance) : std::string()) << "}\n";
    }
  }

  void emit_targets(std::ostringstream& y) {
    if (targets_.empty()) return;
    y << "targets:\n";
    for (auto& [id, t] : targets_) {
      // A rehearsal route: the RT trajectories, one after the other, of the actions of the sequence that
      // films it longest (sequences run side by side, often along different parts of the course).
      std::vector<Vec2> route;
      double speed = 0.0, longest = -1.0;
      for (const auto& s : sequences_) {
        std::vector<Vec2> r;
        double v = 0.0, filmed = 0.0;
        for (const auto& a : s.actions) {
          const RtChoice rt = action_rt(a);
          bool films = rt.target == id;
          for (const auto& role : a.roles) films = films || target_id(role.identifier_params) == id;
          if (!films) continue;
          filmed += a.duration;
          if (v <= 0) v = speed_ms(a);
          for (const auto& p : rt_path(a)) {
            if (r.empty() || (p - r.back()).norm() > 1e-3) r.push_back(p);
          }
        }
        if (filmed > longest) {
          longest = filmed;
          route = r;
          speed = v;
        }
      }
      if (o_.target_speed > 0) speed = o_.target_speed;
      if (speed <= 0) {
        speed = 1.0;
        note("target" + std::to_string(id) + ": no formation speed to move at: its simulated route is run at 1 m/s");
      }
      const std::string source = t.gps && t.visual ? "gps+visual" : t.visual ? "visual" : "gps";
      y << "  - id: target" << id << "\n    source: " << source << "\n    sim: {route: [";
      for (std::size_t i = 0; i < route.size(); ++i) y << (i ? ", " : "") << xy(route[i]);
      y << "], speed: " << fixed(speed, 3) << ", start: {event: " << quoted(event_) << "}}\n";
    }
    note(
        "GPS targets get a simulated route along the RT trajectories of the sequence that films them longest, "
        "started on the event");
  }

  void emit_shots(std::ostringstream& y) {
    std::set<std::string> used;
    for (std::size_t si = 0; si < sequences_.size(); ++si) {
      const auto& s = sequences_[si];
      double delay = 0.0;
      std::vector<std::string> previous;  // per role index: the shot before, on the same drone
      for (std::size_t ai = 0; ai < s.actions.size(); ++ai) {
        const Action& a = s.actions[ai];
        std::vector<std::string> ids;
        for (std::size_t ri = 0; ri < a.roles.size(); ++ri) {
          const std::string id = emit_shot(y, a, a.roles[ri], si, ai, ri, delay,
                                           ri < previous.size() ? previous[ri] : std::string(), used);
          ids.push_back(id);
        }
        previous = ids;
        delay += a.duration;
      }
    }
  }

  std::string emit_shot(std::ostringstream& y, const Action& a, const Role& r, std::size_t si, std::size_t ai,
                        std::size_t ri, double delay, const std::string& after, std::set<std::string>& used) {
    const std::string type = shot_type(r.name);
    if (type.empty()) {
      error(r.line, r.path + ".name", "'" + r.name + "' is not a shooting type");
      return "";
    }
    std::string id = "s" + std::to_string(si + 1) + "-" + std::to_string(ai + 1) + "-" + type;
    if (a.roles.size() > 1) id += "-" + std::to_string(ri + 1);
    while (used.count(id) != 0) id += "b";
    used.insert(id);
    const std::string fr = framing(r.framing);
    if (fr.empty()) note(r.path + ": framing '" + r.framing + "' unknown: medium");
    y << "  - id: " << id << "\n    type: " << type << "\n    framing: " << (fr.empty() ? "medium" : fr) << "\n";
    if (!a.name.empty()) y << "    # " << a.name << "\n";
    if (!after.empty()) {
      y << "    start: {after: " << after << "}\n";
    } else {
      y << "    start: {event: " << quoted(event_) << (delay > 0 ? ", delay: " + fixed(delay) : "") << "}\n";
    }
    y << "    duration: " << fixed(a.duration) << "\n";
    emit_rt(y, a, type);
    const bool st_none = emit_st(y, a, r, type);
    emit_params(y, r, type, st_none);
    return id;
  }

  void emit_rt(std::ostringstream& y, const Action& a, const std::string& type) {
    RtChoice rt = action_rt(a);
    if ((type == "fly-through" || type == "static" || type == "elevator") && rt.mode != 0) {
      note("a " + type + " keeps to its RT's first point (" + a.path + ": rt_mode " + std::to_string(rt.mode) +
           " not used for it)");
      rt.mode = 0;
    }
    const auto path = rt_path(a);
    std::ostringstream p;
    for (std::size_t i = 0; i < path.size(); ++i) p << (i ? ", " : "") << xy(path[i]);
    if (rt.mode == 2) {
      const double heading =
          path.size() >= 2 ? rad2deg(std::atan2(path[1].y() - path[0].y(), path[1].x() - path[0].x())) : 0.0;
      y << "    rt: {mode: actual-target, target: target" << *rt.target << ", heading: " << fixed(heading, 1) << "}\n";
      return;
    }
    if (rt.mode == 1) {
      if (path.size() < 2) {
        error(a.line, a.path + ".RTTrajectory", "rt_mode 1 (virtual path) needs a rail of two or more points");
        return;
      }
      y << "    rt: {mode: virtual-path, target: target" << *rt.target << ", path: [" << p.str() << "]}\n";
      return;
    }
    double speed = speed_ms(a);
    if (path.size() >= 2 && speed <= 0 && type != "static" && type != "elevator") {
      const double span = a.rt.back().time - a.rt.front().time;
      if (span > 0) {
        speed = path_length(path) / span;
        note(a.path + ": no formationSpeed: the RT's point times give " + fixed(speed, 3) + " m/s");
      } else {
        speed = path_length(path) / a.duration;
        note(a.path + ": no formationSpeed: the rail is flown in the action's duration (" + fixed(speed, 3) + " m/s)");
      }
    }
    y << "    rt: {mode: virtual-traj, path: [" << p.str() << "]";
    if (path.size() >= 2 && speed > 0 && type != "static" && type != "elevator") y << ", speed: " << fixed(speed, 3);
    y << "}\n";
  }

  // Returns true for st none (the shot then needs pan/tilt).
  bool emit_st(std::ostringstream& y, const Action& a, const Role& r, const std::string& type) {
    const bool may_be_none = type == "static" || type == "fly-through";
    const std::string& k = r.identifier;
    if (type == "fly-through") {
      if (k != "NONE") note(r.path + ": a fly-through films no target (" + k + " ignored): st none");
      y << "    st: {type: none}\n";
      return true;
    }
    if (k == "NONE") {
      if (may_be_none) {
        y << "    st: {type: none}\n";
        return true;
      }
      note(r.path + ": a " + type + " films its RT: st none becomes virtual");
      y << "    st: {type: virtual}\n";
      return false;
    }
    if (k == "VIRTUAL" || k == "STATIC" || k.empty()) {
      if (k == "STATIC") note(r.path + ": a STATIC target identifier is filmed as the RT (st virtual)");
      if (k.empty()) note(r.path + ": no targetIdentifier: st virtual");
      y << "    st: {type: virtual}\n";
      return false;
    }
    if (k == "GPS" || k == "VISUAL" || k == "VISUAL_GPS") {
      const int id = target_id(r.identifier_params).value_or(action_rt(a).target.value_or(1));
      y << "    st: {type: real, target: target" << id << "}\n";
      return false;
    }
    error(r.line, r.path + ".targetIdentifier", "'" + k + "' is not a target identifier");
    return false;
  }

  void emit_params(std::ostringstream& y, const Role& r, const std::string& type, bool st_none) {
    static const std::map<std::string, std::vector<std::string>> keys{
        {"static", {"z_0"}},
        {"fly-through", {"z_0"}},
        {"elevator", {"z_s", "z_e"}},
        {"chase", {"x_s", "x_e", "z_0"}},
        {"lead", {"x_s", "x_e", "z_0"}},
        {"flyby", {"x_s", "x_e", "y_0", "z_0"}},
        {"lateral", {"y_0", "z_0"}},
        {"establish", {"x_s", "x_e", "z_s", "z_e"}},
        {"orbit", {"r_0", "azimuth_s", "azimuth_speed", "z_0"}}};
    std::ostringstream out;
    bool first = true;
    auto put = [&](const std::string& k, double v) {
      out << (first ? "" : ", ") << k << ": " << fixed(v, 4);
      first = false;
    };
    for (const auto& k : keys.at(type)) {
      const json& p = r.params.contains(k) ? r.params[k] : json();
      const json& v = p.is_object() && p.contains("value") ? p["value"] : p;
      if (!v.is_number()) {
        error(r.line, r.path + ".params", "a " + r.name + " needs " + k);
        continue;
      }
      const double value = v.get<double>();
      if (k == "azimuth_s") {
        put("azimuth_s", rad2deg(value));
      } else if (k == "azimuth_speed") {
        put("angular_speed", rad2deg(value));
      } else {
        put(k, value);
      }
    }
    if (type == "orbit") note("orbit azimuths and speeds are radians in the original: converted to degrees");
    if (st_none) {
      for (const std::string k : {"pan_s", "tilt_s", "pan_e", "tilt_e"}) {
        const json& tip = r.identifier_params;
        double v = 0.0;
        if (tip.contains(k) && tip[k].is_number()) {
          v = tip[k].get<double>();
        } else {
          note(r.path + ": st none without " + k + ": 0");
        }
        put(k, v);
      }
    }
    y << "    params: {" << out.str() << "}\n";
  }

  struct TargetUse {
    bool gps = false, visual = false;
  };

  std::string file_;
  const XmlImportOptions& o_;
  XmlImport& out_;
  std::string event_, id_;
  std::vector<std::string> team_;
  std::vector<Vec2> homes_;
  std::vector<Sequence> sequences_;
  GeoPoint origin_;
  std::map<int, TargetUse> targets_;
};

}  // namespace

XmlImport import_multidrone_xml(const std::string& xml, const std::string& file, const XmlImportOptions& options) {
  XmlImport out;
  Importer(file, options, out).run(xml);
  if (!out.diagnostics.empty()) out.yaml.reset();
  return out;
}

bool is_mission_xml(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".xml";
}

}  // namespace cf
