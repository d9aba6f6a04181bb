#include "firmware_run.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "cf/common/mission/mission_loader.hpp"
#include "cf/test/report_json.hpp"

namespace cf::test {

using nlohmann::json;

FirmwareRun fly_on_firmware(const FirmwareFleet& fleet, const std::string& mission, const TempDir& dir,
                            const std::vector<std::pair<std::string, double>>& events,
                            const std::vector<std::string>& extra, double event_lead) {
  FirmwareRun run;
  run.mission = mission;
  run.out = dir.file("out");
  const int domain = unique_domain_id();
  std::vector<std::string> argv{bin("cinefleet"),
                                "run",
                                source(mission),
                                "--domain",
                                std::to_string(domain),
                                "--out",
                                run.out,
                                "--timeout",
                                "400",
                                "--manual-events",
                                "--set",
                                "mission_controller.event_lead=" + std::to_string(event_lead)};
  for (const auto& a : firmware_run_args()) argv.push_back(a);
  for (const auto& a : fleet.run_args()) argv.push_back(a);
  argv.insert(argv.end(), extra.begin(), extra.end());
  ProcessResult result;
  std::thread runner([&] { result = run_process(argv, std::chrono::seconds(600)); });
  for (const auto& [id, at] : events) {
    if (!reach_mission_time(domain, at - event_lead, std::chrono::seconds(400))) break;
    (void)run_process({bin("cinefleet"), "event", id, "--domain", std::to_string(domain)}, std::chrono::seconds(30));
  }
  runner.join();
  run.exit_code = result.exit_code;
  run.output = result.output;
  run.report = json::parse(read_file(run.out + "/report.json"), nullptr, false);
  run.log = json::parse(read_file(run.out + "/mission_log.json"), nullptr, false);
  return run;
}

namespace {

// When the plan had the shot start, moved by how much later than expected its chain's event came.
double planned_start(const FirmwareRun& run, const Mission& mission, const ShotSpec& shot, const std::string& drone) {
  double planned = -1.0;
  for (const auto& p : run.log["plans"]) {
    if (p["drone"] != drone) continue;
    for (const auto& a : p["actions"]) {
      if (a["id"] == shot.id) planned = a["planned_start"];
    }
  }
  const ShotSpec* head = &shot;
  while (!head->after.empty()) head = mission.shot(head->after);
  for (const auto& e : run.report["events"]) {
    const EventSpec* spec = mission.event(e["id"]);
    if (e["id"] == head->start_event && spec != nullptr) planned += e["time"].get<double>() - spec->expected_at;
  }
  return planned;
}

}  // namespace

void expect_every_shot_within_the_bars(const FirmwareRun& run) {
  ASSERT_FALSE(run.report.is_discarded()) << run.output;
  const auto load = load_mission_file(source(run.mission));
  ASSERT_TRUE(load.mission);
  const Mission& m = *load.mission;
  EXPECT_EQ(run.report["final_state"], "completed") << run.report["message"];
  EXPECT_NE(run.report["measured_from"]["position"].get<std::string>().find("position estimates"), std::string::npos);
  for (const auto& shot : m.shots) {
    const json* s = report_shot(run.report, shot.id);
    ASSERT_NE(s, nullptr) << shot.id;
    ASSERT_EQ((*s)["status"], "done") << s->dump();
    const double position_bar = shot.rt_mode == RtMode::VirtualTraj ? 0.3 : 0.5;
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

void expect_the_fence_accepted(const FirmwareRun& run, const std::vector<std::string>& drones) {
  for (const auto& d : drones) {
    const std::string log = read_file(run.out + "/logs/ual-" + d + ".log");
    EXPECT_NE(log.find("the autopilot accepted the fence"), std::string::npos) << d;
  }
}

}  // namespace cf::test
