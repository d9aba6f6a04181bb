#include <algorithm>

#include "cf/report/report.hpp"

namespace cf::report {

using nlohmann::json;

namespace {

// A flown conflict was foreseen when the plan had the same pair closer than the separation at about the
// same time: avoidance acts up to its time horizon before the closest instant (collision_avoidance.
// time_horizon, 6 s), and a flight's timing drifts from its plan by a few seconds (a drone arrives early
// and waits, an event comes late).
constexpr double kAvoidanceHorizon = 6.0;
constexpr double kTimingSlack = 5.0;

const json* foreseen_by(const std::string& a, const std::string& b, double start, double end, const json& planned) {
  for (const auto& p : planned) {
    const std::string pa = p["drones"][0], pb = p["drones"][1];
    if (!((pa == a && pb == b) || (pa == b && pb == a))) continue;
    const double from = p["start"].get<double>() - kAvoidanceHorizon - kTimingSlack;
    const double to = p["end"].get<double>() + kTimingSlack;
    if (from <= end && to >= start) return &p;
  }
  return nullptr;
}

}  // namespace

json conflict_report(const Mission& mission, const json& log, const Truth& truth, double after) {
  const auto home_z = [&](const std::string& id) {
    const auto d =
        std::find_if(mission.drones.begin(), mission.drones.end(), [&](const DroneSpec& s) { return s.id == id; });
    return d == mission.drones.end() ? 0.0 : d->home.z();
  };
  json out = json::array();
  const json planned_conflicts = log.value("planned_conflicts", json::array());
  for (const auto& c : log.value("conflicts", json::array())) {
    const std::string a = c["drones"][0], b = c["drones"][1];
    const double start = c["start"], end = c["end"];
    json r = c;
    const json* planned = foreseen_by(a, b, start, end, planned_conflicts);
    r["predicted"] = planned != nullptr;
    if (planned != nullptr) r["planned_at"] = (*planned)["at"];
    const auto ta = truth.drones.find(a), tb = truth.drones.find(b);
    if (ta != truth.drones.end() && tb != truth.drones.end()) {
      const Closest closest = closest_pair(ta->second, home_z(a), tb->second, home_z(b), start, end + after);
      if (closest.time >= 0) {
        r["min_distance_m"] = closest.distance;
        r["min_distance_time_s"] = closest.time;
      }
    }
    json lost = json::object();
    json shots = json::array();
    // A drone loses shot time only while it avoided (its own warnings); one that had the way flew on.
    // A log without the per-drone spans counts the whole conflict against both.
    const json avoiding = c.value("avoiding", json());
    for (const std::string& drone : {a, b}) {
      double seconds = 0.0;
      double from = start, to = end;
      if (avoiding.is_object()) {
        if (!avoiding.contains(drone)) {
          lost[drone] = 0.0;
          continue;
        }
        from = avoiding[drone][0];
        to = avoiding[drone][1];
      }
      for (const auto& act : log.value("actions", json::array())) {
        if (act["kind"] != "shoot" || act["drone"] != drone || act["start"].get<double>() < 0) continue;
        const double shot_end = act["end"].get<double>() >= 0 ? act["end"].get<double>() : to;
        const double overlap = std::min(to, shot_end) - std::max(from, act["start"].get<double>());
        if (overlap <= 0) continue;
        seconds += overlap;
        shots.push_back(act["id"]);
      }
      lost[drone] = c.value("avoided", true) ? seconds : 0.0;
    }
    r["shot_time_lost_s"] = lost;
    r["shots"] = shots;
    out.push_back(r);
  }
  return out;
}

}  // namespace cf::report
