#include "firmware_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "cf/common/geometry.hpp"
#include "cf/common/mission/mission_loader.hpp"
#include "cf/test/report_json.hpp"

namespace cf::test {

using nlohmann::json;

namespace {

// A mission in the source tree, or a file a test wrote (an absolute path).
std::string mission_file(const std::string& mission) {
  return mission.front() == '/' ? mission : source(mission);
}

// `cinefleet run` with `args`, the events raised by hand at their mission times, `event_lead` s ahead.
FirmwareRun fly(FirmwareKind kind, const std::string& mission, const std::string& out, std::vector<std::string> args,
                const std::vector<std::pair<std::string, double>>& events, double event_lead, double speed,
                double timeout = 400.0) {
  FirmwareRun run;
  run.kind = kind;
  run.mission = mission;
  run.out = out;
  const int domain = unique_domain_id();
  std::vector<std::string> argv{bin("cinefleet"),
                                "run",
                                mission_file(mission),
                                "--domain",
                                std::to_string(domain),
                                "--out",
                                run.out,
                                "--timeout",
                                std::to_string(timeout),
                                "--speed",
                                std::to_string(speed),
                                "--manual-events",
                                "--set",
                                "mission_controller.event_lead=" + std::to_string(event_lead)};
  argv.insert(argv.end(), args.begin(), args.end());
  ProcessResult result;
  std::thread runner([&] { result = run_process(argv, std::chrono::seconds(600)); });
  for (const auto& [id, at] : events) {
    // A run over before the event's time gives up waiting soon after it should have come.
    const auto wait = std::chrono::seconds(static_cast<int>((at - event_lead) / speed) + 90);
    if (!reach_mission_time(domain, at - event_lead, wait)) break;
    (void)run_process({bin("cinefleet"), "event", id, "--domain", std::to_string(domain)}, std::chrono::seconds(30));
  }
  runner.join();
  run.exit_code = result.exit_code;
  run.output = result.output;
  run.report = json::parse(read_file(run.out + "/report.json"), nullptr, false);
  run.log = json::parse(read_file(run.out + "/mission_log.json"), nullptr, false);
  return run;
}

}  // namespace

FirmwareRun fly_on_firmware(const FirmwareFleet& fleet, const std::string& mission, const TempDir& dir,
                            const std::vector<std::pair<std::string, double>>& events,
                            const std::vector<std::string>& extra, double event_lead, double timeout) {
  std::vector<std::string> args = firmware_run_args();
  for (const auto& a : fleet.run_args()) args.push_back(a);
  args.insert(args.end(), extra.begin(), extra.end());
  return fly(fleet.kind(), mission, dir.file("out"), args, events, event_lead, fleet.speedup(), timeout);
}

FirmwareRun fly_on_simulated_autopilots(FirmwareKind kind, const std::string& mission, const TempDir& dir,
                                        const std::vector<std::pair<std::string, double>>& events, double speed) {
  return fly(kind, mission, dir.file("simulated"),
             {"--set", "ual.backend=mavlink", "--set", std::string("simulator.mavlink.dialect=") + to_string(kind)},
             events, 3.0, speed);
}

namespace {

double plan_of(const FirmwareRun& run, const std::string& shot, const std::string& drone) {
  double planned = -1.0;
  for (const auto& p : run.log["plans"]) {
    if (p["drone"] != drone) continue;
    for (const auto& a : p["actions"]) {
      if (a["id"] == shot) planned = a["planned_start"];
    }
  }
  return planned;
}

// When the plan has the shot start, as the scheduler holds it: the chain's first shot at its event's
// time plus delay, or later if the plan has the drone ready later; every shot after it moved as much.
double planned_start(const FirmwareRun& run, const Mission& mission, const ShotSpec& shot, const std::string& drone) {
  const ShotSpec* head = &shot;
  while (!head->after.empty()) head = mission.shot(head->after);
  const double head_planned = plan_of(run, head->id, drone);
  double head_expected = head_planned;
  for (const auto& e : run.report["events"]) {
    if (e["id"] == head->start_event)
      head_expected = std::max(head_planned, e["time"].get<double>() + head->start_delay);
  }
  return plan_of(run, shot.id, drone) + (head_expected - head_planned);
}

}  // namespace

namespace {

// 0.3 m on a virtual rail, 0.5 m following a target, on either firmware.
double position_bar_of(const ShotSpec& shot) {
  return shot.rt_mode == RtMode::VirtualTraj ? 0.3 : 0.5;
}

}  // namespace

void expect_every_shot_within_the_bars(const FirmwareRun& run) {
  ASSERT_FALSE(run.report.is_discarded()) << run.output;
  const auto load = load_mission_file(mission_file(run.mission));
  ASSERT_TRUE(load.mission);
  const Mission& m = *load.mission;
  EXPECT_EQ(run.report["final_state"], "completed") << run.report["message"];
  EXPECT_NE(run.report["measured_from"]["position"].get<std::string>().find("position estimates"), std::string::npos);
  for (const auto& shot : m.shots) {
    const json* s = report_shot(run.report, shot.id);
    ASSERT_NE(s, nullptr) << shot.id;
    ASSERT_EQ((*s)["status"], "done") << s->dump();
    const double position_bar = position_bar_of(shot);
    const double pointing_bar = shot.st_type == StType::Real ? 3.0 : 1.0;
    EXPECT_LT((*s)["position_error_rms_settled_m"].get<double>(), position_bar) << shot.id << " " << s->dump();
    EXPECT_LT((*s)["pointing_error_rms_settled_deg"].get<double>(), pointing_bar) << shot.id << " " << s->dump();
    const double plan = planned_start(run, m, shot, (*s)["drone"]);
    EXPECT_NEAR((*s)["start"].get<double>(), plan, 0.5) << shot.id << " planned at " << plan;
    std::cout << shot.id << " on " << (*s)["drone"].get<std::string>() << ": position "
              << (*s)["position_error_rms_settled_m"] << " m, pointing " << (*s)["pointing_error_rms_settled_deg"]
              << " deg, start " << (*s)["start"] << " (planned " << plan << "), " << (*s)["footage"] << "\n";
  }
  for (const auto& [event, skew] : run.report["event_start_skew_ms"].items()) {
    EXPECT_LT(skew.get<double>(), 20.0) << event;
    std::cout << event << " skew " << skew << " ms\n";
  }
}

namespace {

// Each drone's (take-off, landing) durations in a run's log.
std::map<std::string, std::pair<double, double>> take_off_and_landing(const FirmwareRun& run) {
  std::map<std::string, std::pair<double, double>> d;
  for (const auto& a : run.log["actions"]) {
    const double took = a["end"].get<double>() - a["start"].get<double>();
    if (a["kind"] == "take-off") d[a["drone"]].first = took;
    if (a["kind"] == "land") d[a["drone"]].second = took;
  }
  return d;
}

void expect_within_a_fifth(double real, double simulated, const std::string& what) {
  EXPECT_GT(real, 0.0) << what;
  EXPECT_NEAR(simulated / real, 1.0, 0.2) << what << ": real " << real << " s, simulated " << simulated << " s";
  std::cout << what << ": real " << real << " s, simulated " << simulated << " s (" << simulated / real << ")\n";
}

}  // namespace

void expect_durations_alike(const FirmwareRun& real, const FirmwareRun& simulated) {
  ASSERT_EQ(simulated.exit_code, 0) << simulated.output;
  const auto r = take_off_and_landing(real);
  const auto s = take_off_and_landing(simulated);
  for (const auto& [drone, times] : r) {
    ASSERT_TRUE(s.count(drone)) << drone;
    expect_within_a_fifth(times.first, s.at(drone).first, drone + " take-off");
    expect_within_a_fifth(times.second, s.at(drone).second, drone + " landing");
  }
  expect_within_a_fifth(real.report["mission_duration_s"], simulated.report["mission_duration_s"], "the mission");
}

void expect_telemetry_report_as_truth(const FirmwareRun& simulated) {
  // Arrange: the run's recording, reported again from the drones' own telemetry.
  const std::string out = simulated.out + "/from-telemetry";
  const auto r = run_process({bin("cinefleet-report"), source(simulated.mission), simulated.out + "/run.mcap",
                              "--paths", "telemetry", "--out", out},
                             std::chrono::seconds(120));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json telemetry = json::parse(read_file(out + "/report.json"), nullptr, false);
  ASSERT_FALSE(telemetry.is_discarded()) << r.output;
  EXPECT_NE(telemetry["measured_from"]["position"].get<std::string>().find("position estimates"), std::string::npos);
  EXPECT_EQ(simulated.report["ground_truth"], true);
  for (const auto& truth : simulated.report["shots"]) {
    const json* t = report_shot(telemetry, truth["id"]);
    ASSERT_NE(t, nullptr) << truth["id"];
    const double dp =
        (*t)["position_error_rms_settled_m"].get<double>() - truth["position_error_rms_settled_m"].get<double>();
    const double da =
        (*t)["pointing_error_rms_settled_deg"].get<double>() - truth["pointing_error_rms_settled_deg"].get<double>();
    EXPECT_LT(std::abs(dp), 0.1) << truth["id"];
    EXPECT_LT(std::abs(da), 0.5) << truth["id"];
    std::cout << truth["id"].get<std::string>() << " from telemetry against truth: position " << dp << " m, pointing "
              << da << " deg\n";
  }
}

void expect_the_fence_accepted(const FirmwareRun& run, const std::vector<std::string>& drones) {
  for (const auto& d : drones) {
    const std::string log = read_file(run.out + "/logs/ual-" + d + ".log");
    EXPECT_NE(log.find("the autopilot accepted the fence"), std::string::npos) << d;
  }
}

}  // namespace cf::test

namespace cf::test {

namespace {

// An optical axis (east, north, up) from its heading (clockwise from north) and tilt (down), degrees.
Vec3 axis_of(double heading_deg, double tilt_deg) {
  const double h = heading_deg * M_PI / 180.0, t = tilt_deg * M_PI / 180.0;
  return {std::cos(t) * std::sin(h), std::cos(t) * std::cos(h), -std::sin(t)};
}

// The log's axis at log time `t`, between its two samples around it (none where they are far apart).
std::optional<Vec3> logged_axis_at(const std::vector<std::pair<double, Vec3>>& log, double t) {
  const auto after = std::lower_bound(log.begin(), log.end(), t, [](const auto& s, double v) { return s.first < v; });
  if (after == log.begin() || after == log.end()) return std::nullopt;
  const auto before = std::prev(after);
  const double span = after->first - before->first;
  if (span > 0.5) return std::nullopt;
  const double f = span > 0 ? (t - before->first) / span : 0.0;
  return Vec3(((1 - f) * before->second + f * after->second).normalized());
}

struct Reported {
  double t;  // mission s
  Vec3 axis;
  std::string shot;
};

// The drone's reported gimbal attitudes (its recording's onboard/gimbal_state) during its shots, and the
// mission time it armed at.
std::pair<std::vector<Reported>, double> reported_pointing(const FirmwareRun& run, const std::string& drone) {
  const auto lines = [&](const std::string& topic) {
    return run_process({bin("cinefleet"), "echo", topic, "--drone", drone, "--from", run.out + "/run.mcap"},
                       std::chrono::seconds(60))
        .output;
  };
  double armed = NAN;
  std::istringstream states(lines("onboard/vehicle_state"));
  for (std::string line; std::isnan(armed) && std::getline(states, line);) {
    const json s = json::parse(line, nullptr, false);
    if (s.is_object() && s.value("flight_state", 0) != 0) armed = s["stamp"].get<double>();
  }
  std::vector<Reported> out;
  std::istringstream gimbal(lines("onboard/gimbal_state"));
  for (std::string line; std::getline(gimbal, line);) {
    const json g = json::parse(line, nullptr, false);
    if (!g.is_object()) continue;
    const double t = g["stamp"].get<double>();
    for (const auto& shot : run.report["shots"]) {
      if (shot["drone"] != drone || !shot["start"].is_number() || t < shot["start"].get<double>() ||
          t > shot["end"].get<double>())
        continue;
      const auto& q = g["attitude"];
      const Quat attitude(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
      out.push_back({t, attitude.normalized() * Vec3::UnitX(), shot["id"].get<std::string>()});
    }
  }
  return {out, armed};
}

}  // namespace

void expect_gimbal_as_the_autopilot_logged(const FirmwareRun& run, const std::map<std::string, std::string>& logs,
                                           const std::string& reader) {
  ASSERT_FALSE(logs.empty()) << "no autopilot log";
  for (const auto& [drone, file] : logs) {
    // Arrange: the log's pointing, and ours.
    const auto read = run_process({"/usr/bin/node", reader, file}, std::chrono::seconds(120));
    ASSERT_EQ(read.exit_code, 0) << read.output;
    const json l = json::parse(last_json_line(read.output), nullptr, false);
    ASSERT_TRUE(l.is_object() && !l["samples"].empty()) << drone << ": " << read.output.substr(0, 2000);
    std::vector<std::pair<double, Vec3>> logged;
    for (const auto& s : l["samples"]) logged.emplace_back(s[0].get<double>(), axis_of(s[1], s[2]));
    const double log_armed = l["armed_at"].is_number() ? l["armed_at"].get<double>() : logged.front().first;
    const auto [reported, armed] = reported_pointing(run, drone);
    ASSERT_FALSE(std::isnan(armed)) << drone;
    ASSERT_GT(reported.size(), 100U) << drone;
    // The log's clock is the autopilot's, which under load runs slower than the wall's: a log time is
    // set against the mission's by the arming, a shift and a rate, those that fit the pointing best.
    struct Clock {
      double shift = 0, rate = 1;
    };
    const auto log_time = [&](const Clock& k, double t) { return log_armed + (t - armed - k.shift) / k.rate; };
    const auto fit = [&](const Clock& k, std::size_t stride) {
      double sum = 0;
      int n = 0;
      for (std::size_t i = 0; i < reported.size(); i += stride)
        if (const auto a = logged_axis_at(logged, log_time(k, reported[i].t))) {
          sum += std::pow(std::acos(std::clamp(a->dot(reported[i].axis), -1.0, 1.0)), 2);
          ++n;
        }
      return n > 0 ? std::sqrt(sum / n) : INFINITY;
    };
    Clock best;
    double best_rms = INFINITY;
    const auto search = [&](Clock around, double shift_span, double shift_step, double rate_span, double rate_step,
                            std::size_t stride) {
      best_rms = INFINITY;
      for (double r = -rate_span; r <= rate_span + 1e-12; r += rate_step)
        for (double d = -shift_span; d <= shift_span + 1e-12; d += shift_step) {
          const Clock k{around.shift + d, around.rate + r};
          if (const double e = fit(k, stride); e < best_rms) best_rms = e, best = k;
        }
    };
    search(Clock{}, 3.0, 0.05, 0.05, 0.002, 8);
    search(best, 0.05, 0.005, 0.002, 0.0002, 2);
    // Act: each shot's reported pointing against the log's.
    std::map<std::string, std::pair<double, int>> by_shot;
    for (const auto& r : reported)
      if (const auto a = logged_axis_at(logged, log_time(best, r.t))) {
        auto& [sum, n] = by_shot[r.shot];
        sum += std::pow(std::acos(std::clamp(a->dot(r.axis), -1.0, 1.0)) * 180.0 / M_PI, 2);
        ++n;
      }
    // Assert
    std::cout << drone << ": the " << l["format"].get<std::string>() << " log's clock " << best.shift
              << " s from the arming's, its rate " << best.rate << " of the mission's\n";
    EXPECT_FALSE(by_shot.empty()) << drone;
    for (const auto& [shot, e] : by_shot) {
      const double rms = std::sqrt(e.first / e.second);
      std::cout << shot << " on " << drone << ": reported pointing against the autopilot's log " << rms << " deg RMS ("
                << e.second << " samples)\n";
      EXPECT_LT(rms, 0.5) << shot << " on " << drone;
      EXPECT_GT(e.second, 20) << shot << " on " << drone;
    }
  }
}

}  // namespace cf::test
