// The semantic rules of the mission format: references, after-chains, shot/RT/ST combinations (paper
// section III.B-C), value ranges and the geofence.
#include <map>
#include <set>

#include "cf/common/mission/mission_loader.hpp"

namespace cf {
namespace {

class RuleChecker {
 public:
  RuleChecker(const Mission& m, Diagnostics& out) : m_(m), out_(out) {}

  void run() {
    if (m_.drones.empty()) add(1, "drones", "at least one drone is required");
    unique_ids();
    drones();
    targets();
    events();
    for (std::size_t i = 0; i < m_.shots.size(); ++i) shot(i);
    after_chains();
    geofence();
  }

 private:
  void add(int line, const std::string& path, const std::string& msg) { out_.push_back({m_.file, line, path, msg}); }

  template <typename T>
  static int line(const T& spec, const std::string& key) {
    const auto it = spec.lines.find(key);
    return it != spec.lines.end() && it->second > 0 ? it->second : spec.line;
  }

  template <typename T>
  void unique_in(const std::vector<T>& items, const std::string& section) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const auto path = section + "[" + std::to_string(i) + "].id";
      if (items[i].id.empty()) continue;  // already reported as missing
      if (!seen.insert(items[i].id).second) add(line(items[i], "id"), path, "duplicate id '" + items[i].id + "'");
    }
  }

  void unique_ids() {
    unique_in(m_.drones, "drones");
    unique_in(m_.targets, "targets");
    unique_in(m_.events, "events");
    unique_in(m_.shots, "shots");
  }

  void drones() {
    for (std::size_t i = 0; i < m_.drones.size(); ++i) {
      const auto& d = m_.drones[i];
      const auto p = "drones[" + std::to_string(i) + "].";
      if (d.endurance <= 0) add(line(d, "endurance"), p + "endurance", "must be > 0");
      if (d.max_speed <= 0) add(line(d, "max_speed"), p + "max_speed", "must be > 0");
    }
  }

  void targets() {
    for (std::size_t i = 0; i < m_.targets.size(); ++i) {
      const auto& t = m_.targets[i];
      const auto p = "targets[" + std::to_string(i) + "].sim.";
      if (!t.has_sim) continue;
      if (!t.track_file.empty()) {
        if (!t.route.empty()) add(line(t, "sim.route"), p + "route", "give a route or a track, not both");
        continue;
      }
      if (t.route.empty()) add(line(t, "sim.route"), p + "route", "needs at least one point (or a track)");
      if (t.route.size() >= 2 && t.speed <= 0)
        add(line(t, "sim.speed"), p + "speed", "must be > 0 for a route of two or more points");
      if (!t.start_event.empty() && !m_.event(t.start_event)) {
        add(line(t, "sim.start.event"), p + "start.event", "unknown event '" + t.start_event + "'");
      }
    }
  }

  void events() {
    for (std::size_t i = 0; i < m_.events.size(); ++i) {
      const auto& e = m_.events[i];
      const auto p = "events[" + std::to_string(i) + "].";
      if (!e.automatic) continue;
      if (!e.when_target.empty() && !m_.target(e.when_target)) {
        add(line(e, "when.target"), p + "when.target", "unknown target '" + e.when_target + "'");
      }
      if (e.when_radius <= 0) add(line(e, "when.radius"), p + "when.radius", "must be > 0");
    }
  }

  void shot(std::size_t i) {
    const auto& s = m_.shots[i];
    const auto p = "shots[" + std::to_string(i) + "].";
    const std::string type = to_string(s.type);
    if (s.duration <= 0) add(line(s, "duration"), p + "duration", "must be > 0");
    if (!s.start_event.empty() && !m_.event(s.start_event)) {
      add(line(s, "start.event"), p + "start.event", "unknown event '" + s.start_event + "'");
    }
    if (!s.after.empty() && !m_.shot(s.after))
      add(line(s, "start.after"), p + "start.after", "unknown shot '" + s.after + "'");
    if (!s.after.empty() && s.after == s.id)
      add(line(s, "start.after"), p + "start.after", "a shot cannot follow itself");
    if (!s.drone.empty() && !m_.drone(s.drone)) add(line(s, "drone"), p + "drone", "unknown drone '" + s.drone + "'");
    rt(s, p, type);
    st(s, p, type);
    params(s, p);
  }

  void rt(const ShotSpec& s, const std::string& p, const std::string& type) {
    const bool has_path = s.rt_path_given;
    const bool virtual_only =
        s.type == ShotType::Static || s.type == ShotType::FlyThrough || s.type == ShotType::Elevator;
    if (virtual_only && s.rt_mode != RtMode::VirtualTraj) {
      add(line(s, "rt.mode"), p + "rt.mode", type + " shots need mode virtual-traj");
    }
    switch (s.rt_mode) {
      case RtMode::VirtualTraj:
        if (!has_path || s.rt_path.empty()) add(line(s, "rt.path"), p + "rt.path", "required for mode virtual-traj");
        if (s.rt_path.size() >= 2 && s.rt_speed <= 0 && s.type != ShotType::Static && s.type != ShotType::Elevator) {
          add(line(s, "rt.speed"), p + "rt.speed",
              "required (> 0) for mode virtual-traj with a path of two or more points");
        }
        break;
      case RtMode::VirtualPath:
        if (!has_path || s.rt_path.size() < 2)
          add(line(s, "rt.path"), p + "rt.path", "a rail of two or more points is required for mode virtual-path");
        if (s.rt_target.empty()) add(line(s, "rt"), p + "rt.target", "required for mode virtual-path");
        break;
      case RtMode::ActualTarget:
        if (s.rt_target.empty()) add(line(s, "rt"), p + "rt.target", "required for mode actual-target");
        if (has_path) add(line(s, "rt.path"), p + "rt.path", "mode actual-target follows the target, it takes no path");
        break;
    }
    if (s.rt_speed_given && s.rt_speed <= 0) {
      add(line(s, "rt.speed"), p + "rt.speed", "must be > 0");
    }
    if (!s.rt_target.empty() && !m_.target(s.rt_target)) {
      add(line(s, "rt.target"), p + "rt.target", "unknown target '" + s.rt_target + "'");
    }
  }

  void st(const ShotSpec& s, const std::string& p, const std::string& type) {
    if (s.type == ShotType::FlyThrough && s.st_type != StType::None) {
      add(line(s, "st.type"), p + "st.type", "fly-through shots need st type none");
    }
    const bool pointing_shot = s.type != ShotType::Static && s.type != ShotType::FlyThrough;
    if (pointing_shot && s.st_type == StType::None) {
      add(line(s, "st.type"), p + "st.type", type + " shots film a target: st type virtual or real");
    }
    if (s.st_type == StType::Real && s.st_target.empty())
      add(line(s, "st"), p + "st.target", "required for st type real");
    if (s.st_type != StType::Real && !s.st_target.empty()) {
      add(line(s, "st.target"), p + "st.target", "only st type real has a target");
    }
    if (!s.st_target.empty() && !m_.target(s.st_target)) {
      add(line(s, "st.target"), p + "st.target", "unknown target '" + s.st_target + "'");
    }
  }

  void params(const ShotSpec& s, const std::string& p) {
    const auto& q = s.params;
    auto at = [&](const char* k) { return line(s, std::string("params.") + k); };
    if (s.type == ShotType::Orbit && q.r_0 <= 0) add(at("r_0"), p + "params.r_0", "radius must be > 0");
    if (s.type == ShotType::Chase && (q.x_s > 0 || q.x_e > 0)) {
      add(at(q.x_s > 0 ? "x_s" : "x_e"), p + (q.x_s > 0 ? "params.x_s" : "params.x_e"),
          "a chase films from behind: x must be <= 0");
    }
    if (s.type == ShotType::Lead && (q.x_s < 0 || q.x_e < 0)) {
      add(at(q.x_s < 0 ? "x_s" : "x_e"), p + (q.x_s < 0 ? "params.x_s" : "params.x_e"),
          "a lead films from the front: x must be >= 0");
    }
  }

  void after_chains() {
    std::map<std::string, std::string> follower;  // shot -> the shot that follows it
    for (std::size_t i = 0; i < m_.shots.size(); ++i) {
      const auto& s = m_.shots[i];
      if (s.after.empty() || !m_.shot(s.after)) continue;
      const auto [it, fresh] = follower.emplace(s.after, s.id);
      if (!fresh) {
        add(line(s, "start.after"), "shots[" + std::to_string(i) + "].start.after",
            "shot '" + s.after + "' is already followed by '" + it->second + "' (one drone flies one shot at a time)");
      }
    }
    for (std::size_t i = 0; i < m_.shots.size(); ++i) {
      const auto& s = m_.shots[i];
      std::set<std::string> visited{s.id};
      const ShotSpec* cur = &s;
      std::string pin = s.drone;
      while (cur && !cur->after.empty()) {
        const ShotSpec* prev = m_.shot(cur->after);
        if (!prev) break;
        if (!visited.insert(prev->id).second) {
          add(line(s, "start.after"), "shots[" + std::to_string(i) + "].start.after",
              "'after' chain has a cycle through '" + prev->id + "'");
          break;
        }
        if (!pin.empty() && !prev->drone.empty() && prev->drone != pin) {
          add(line(s, "drone"), "shots[" + std::to_string(i) + "].drone",
              "pinned to '" + pin + "' but follows '" + prev->id + "' pinned to '" + prev->drone + "'");
          break;
        }
        if (pin.empty()) pin = prev->drone;
        cur = prev;
      }
    }
  }

  void inside(const Vec3& p, int at, const std::string& path) {
    if (!inside_polygon(m_.map.geofence, p.head<2>())) add(at, path, "position is outside the geofence");
  }

  void geofence() {
    if (m_.map.geofence.size() < 3) return;
    for (std::size_t i = 0; i < m_.drones.size(); ++i)
      inside(m_.drones[i].home, line(m_.drones[i], "home"), "drones[" + std::to_string(i) + "].home");
    for (std::size_t i = 0; i < m_.shots.size(); ++i) {
      for (std::size_t k = 0; k < m_.shots[i].rt_path.size(); ++k) {
        inside(m_.shots[i].rt_path[k], line(m_.shots[i], "rt.path"),
               "shots[" + std::to_string(i) + "].rt.path[" + std::to_string(k) + "]");
      }
    }
    for (std::size_t i = 0; i < m_.targets.size(); ++i) {
      for (std::size_t k = 0; k < m_.targets[i].route.size(); ++k) {
        inside(m_.targets[i].route[k], line(m_.targets[i], "sim.route"),
               "targets[" + std::to_string(i) + "].sim.route[" + std::to_string(k) + "]");
      }
      for (std::size_t k = 0; k < m_.targets[i].track.size(); ++k) {
        inside(m_.targets[i].track[k].position, line(m_.targets[i], "sim.track"),
               "targets[" + std::to_string(i) + "].sim.track (row " + std::to_string(k + 1) + ")");
      }
    }
    for (std::size_t i = 0; i < m_.map.landing_sites.size(); ++i) {
      inside(m_.map.landing_sites[i].position, 1, "map.landing_sites[" + std::to_string(i) + "].position");
    }
  }

  const Mission& m_;
  Diagnostics& out_;
};

}  // namespace

void check_mission_rules(const Mission& mission, Diagnostics& out) {
  RuleChecker(mission, out).run();
}

}  // namespace cf
