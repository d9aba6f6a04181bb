#include "cf/report/report.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace cf::report {

using nlohmann::json;

namespace {

// Whether the camera recorded during [start, end], or what it said it could not do.
std::string footage(const std::vector<DroneSample>& path, double start, double end) {
  std::string problem;
  for (const auto& s : path) {
    if (s.t < start || s.t > end) continue;
    if (s.recording) return "recorded";
    if (!s.camera_problem.empty()) problem = s.camera_problem;
  }
  return problem.empty() ? "not recorded" : problem;
}

}  // namespace

Result<json> build_report(const Mission& mission, const json& log, const Truth& truth, const RunInfo& info) {
  constexpr double kSettle = 2.0;
  json r;
  r["mission"] = mission.id;
  r["completed"] = log.value("state", "") == "completed";
  r["final_state"] = info.final_state.empty() ? log.value("state", "") : info.final_state;
  r["message"] = log.value("message", "");
  r["speed"] = info.speed;
  r["wall_duration_s"] = info.wall_seconds;
  r["mission_duration_s"] = info.mission_seconds;
  r["warnings"] = log.value("warnings", json::array());
  r["ground_truth"] = info.ground_truth;
  if (!info.paths_from.empty()) r["paths_from"] = info.paths_from;
  r["measured_from"] = {{"position", truth.measured_from.position},
                        {"pointing", truth.measured_from.pointing},
                        {"targets", truth.measured_from.targets}};
  r["events"] = json::array();
  std::map<std::string, double> event_time;
  for (const auto& e : log.value("events", json::array())) {
    r["events"].push_back({{"id", e["id"]}, {"time", e["time"]}, {"source", e["source"]}});
    event_time[e["id"]] = e["time"];
  }
  // The director's holds of the gimbals (the dashboard), per drone.
  r["gimbal_by_hand"] = log.value("gimbal_by_hand", json::array());
  std::map<std::string, std::vector<Span>> by_hand;
  for (const auto& h : r["gimbal_by_hand"]) by_hand[h["drone"]].push_back({h["start"], h["end"]});
  r["shots"] = json::array();
  const json actions = log.value("actions", json::array());
  std::map<std::string, std::vector<double>> start_offsets;  // event -> actual start - (event time + delay)
  for (const auto& shot : mission.shots) {
    json s = {{"id", shot.id},    {"type", to_string(shot.type)},
              {"drone", nullptr}, {"status", "not-planned"},
              {"start", nullptr}, {"end", nullptr}};
    for (const auto& u : log.value("uncovered", json::array())) {
      if (u["shot"] == shot.id) s["reason"] = "not covered by the plan: " + u["reason"].get<std::string>();
    }
    // A re-planned shot has a record on each drone it was given to: the one that got furthest tells.
    const auto rank = [](const json& a) {
      const std::string st = a["state"];
      return st == "done" ? 4 : st == "running" ? 3 : st == "waiting-event" ? 2 : st == "failed" ? 1 : 0;
    };
    const json* best = nullptr;
    json history = json::array();
    for (const auto& a : actions) {
      if (a["kind"] != "shoot" || a["id"] != shot.id) continue;
      history.push_back({{"drone", a["drone"]}, {"state", a["state"]}, {"reason", a["reason"]}});
      if (best == nullptr || rank(a) >= rank(*best)) best = &a;
    }
    if (history.size() > 1) s["history"] = history;
    if (best != nullptr) {
      const json& a = *best;
      s["drone"] = a["drone"];
      s["status"] = a["state"];
      s["reason"] = a["reason"];
      s["lateness_s"] = a["lateness"];
      const double start = a["start"];
      const double end = a["end"];
      if (start >= 0) s["start"] = start;
      if (a["scheduled_start"].get<double>() >= 0) s["scheduled_start"] = a["scheduled_start"];
      if (end >= 0) s["end"] = end;
      if (start >= 0 && a["scheduled_start"].get<double>() >= 0 && !shot.start_event.empty()) {
        start_offsets[shot.start_event].push_back(start - a["scheduled_start"].get<double>());
      }
      const std::string drone = a["drone"];
      const auto& holds = by_hand[drone];
      json held = json::array();
      for (const auto& h : holds) {
        if (start >= 0 && h.end >= start && (end < 0 || h.start <= end))
          held.push_back({{"start", std::max(h.start, start)}, {"end", end < 0 ? h.end : std::min(h.end, end)}});
      }
      if (!held.empty()) s["gimbal_by_hand"] = held;
      const auto track = truth.drones.find(drone);
      if (start >= 0 && end > start && track != truth.drones.end()) {
        s["footage"] = footage(track->second, start, end);
        const ShotMetrics m = shot_metrics(shot, track->second, truth, start, end, kSettle, holds);
        s["samples"] = m.samples;
        s["position_error_rms_m"] = m.position_error_rms;
        s["position_error_max_m"] = m.position_error_max;
        s["position_error_rms_settled_m"] = m.position_error_rms_settled;
        s["pointing_error_rms_deg"] = m.pointing_error_rms_deg;
        s["pointing_error_max_deg"] = m.pointing_error_max_deg;
        s["pointing_error_rms_settled_deg"] = m.pointing_error_rms_settled_deg;
        if (m.by_hand_samples > 0) s["pointing_by_hand_samples"] = m.by_hand_samples;
        s["settle_time_s"] = kSettle;
        s["jerk_rms_m_s3"] = m.jerk_rms;
        s["gimbal_rate_rms_deg_s"] = m.gimbal_rate_rms_deg;
        s["st_in_central_third"] = m.st_in_central_third;
        s["pointing_error_by_second_deg"] = m.pointing_error_by_second_deg;
        s["position_error_by_second_m"] = m.position_error_by_second_m;
        s["max_speed_m_s"] = m.max_speed;
        s["travel_direction_error_max_deg"] = m.travel_direction_error_max_deg;
      }
    }
    for (const auto& t : log.value("taken_out", json::array())) {
      if (t["kind"] != "shot" || t["id"] != shot.id || s["status"] == "done") continue;
      s["status"] = "taken-out";  // by the director, before it started (a pending record is replaced)
      s["reason"] = "taken out by " + t["who"].get<std::string>() + " at t=" + json(t["time"]).dump() + " s";
    }
    r["shots"].push_back(s);
  }
  r["event_start_skew_ms"] = json::object();
  for (const auto& [event, offsets] : start_offsets) {
    const auto [lo, hi] = std::minmax_element(offsets.begin(), offsets.end());
    r["event_start_skew_ms"][event] = (*hi - *lo) * 1000.0;
  }
  r["drones"] = json::array();
  for (const auto& d : mission.drones) {
    json dj = {{"id", d.id}, {"landed", false}, {"battery_end", nullptr}, {"distance_m", 0.0}};
    const auto it = truth.drones.find(d.id);
    if (it != truth.drones.end() && !it->second.empty()) {
      // Along the path through points at least 0.2 m apart: a hovering drone's millimetres of jitter,
      // 50 times a second, are no distance flown (and summed they made the figure depend on how many of
      // the rows a recording kept: a best-effort stream).
      constexpr double kStep = 0.2;
      double dist = 0;
      Vec3 counted = it->second.front().p;
      for (const auto& sample : it->second) {
        const double moved = (sample.p - counted).norm();
        if (moved < kStep) continue;
        dist += moved;
        counted = sample.p;
      }
      const auto& last = it->second.back();
      dj["landed"] = last.flight_state == "landed-disarmed" || last.flight_state == "landed-armed";
      dj["battery_end"] = last.battery;
      dj["distance_m"] = dist;
      dj["flight_state_end"] = last.flight_state;
      dj["end_position"] = {last.p.x(), last.p.y(), last.p.z()};
    }
    r["drones"].push_back(dj);
  }
  r["contingencies"] = log.value("contingencies", json::array());
  r["taken_out"] = log.value("taken_out", json::array());
  r["conflicts"] = conflict_report(mission, log, truth, 1.0);
  r["conflicts_not_predicted"] = std::count_if(r["conflicts"].begin(), r["conflicts"].end(),
                                               [](const json& c) { return !c.value("predicted", false); });
  const auto [sep, when] = min_separation(truth, mission);
  r["min_separation_m"] = std::isfinite(sep) ? json(sep) : json(nullptr);
  r["min_separation_time_s"] = when;
  return r;
}

Result<json> read_log(const std::string& dir) {
  json log;
  std::ifstream in(dir + "/mission_log.json");
  if (!in) return make_error(dir + "/mission_log.json cannot be read (did the mission controller start?)");
  try {
    in >> log;
  } catch (const json::exception& e) {
    return make_error(dir + "/mission_log.json: " + e.what());
  }
  return log;
}

Result<json> write_report(const Mission& mission, const std::string& dir, const RunInfo& info, const Truth* paths) {
  auto log = read_log(dir);
  if (!log) return log.error();
  Result<Truth> truth = paths != nullptr ? Result<Truth>(*paths) : read_truth(dir);
  if (!truth) return truth.error();
  RunInfo effective = info;
  if (effective.final_state.empty()) {  // rebuilding an old run: keep what it recorded
    std::ifstream old(dir + "/report.json");
    json prev;
    if (old && (old >> prev)) {
      effective.speed = prev.value("speed", 0.0);
      effective.wall_seconds = prev.value("wall_duration_s", 0.0);
      effective.mission_seconds = prev.value("mission_duration_s", 0.0);
      effective.final_state = prev.value("final_state", "");
    }
  }
  return write_report(mission, *log, *truth, effective, dir);
}

Result<json> write_report(const Mission& mission, const json& log, const Truth& truth, const RunInfo& info,
                          const std::string& dir) {
  auto report = build_report(mission, log, truth, info);
  if (!report) return report.error();
  {
    std::ofstream out(dir + "/report.json");
    if (!(out << report->dump(2) << "\n")) return make_error(dir + "/report.json cannot be written");
  }
  if (auto st = draw_report(mission, log, *report, truth, dir + "/report.png"); !st) return st.error();
  return report;
}

}  // namespace cf::report
