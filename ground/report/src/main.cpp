// cinefleet-report: a run's report.json and report.png from its output folder. Its own executable so
// that the cinefleet command, which the director's alarm runs, does not load OpenCV's hundred and more
// libraries (0.15 s of every command's start); `cinefleet run` and `cinefleet report` run this.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cf/common/mission/mission_loader.hpp"
#include "cf/report/report.hpp"

int main(int argc, char** argv) {
  CLI::App app("cinefleet-report: rebuild report.json and report.png of a run's output folder", "cinefleet-report");
  std::string mission_file, dir;
  cf::report::RunInfo info;
  app.add_option("mission", mission_file, "mission file (YAML, or the original's XML)")->required();
  app.add_option("dir", dir, "the run's output folder (mission_log.json, truth_*.csv)")->required();
  app.add_option("--speed", info.speed, "the run's clock rate");
  app.add_option("--wall-seconds", info.wall_seconds, "how long the run took");
  app.add_option("--mission-seconds", info.mission_seconds, "the mission time it ended at");
  app.add_option("--final-state", info.final_state, "the mission's last state");
  app.add_option("--domain", info.domain, "the run's DDS domain");
  CLI11_PARSE(app, argc, argv);
  const auto load = cf::load_mission_file(mission_file);
  if (!load.mission) {
    for (const auto& d : load.diagnostics) std::cerr << d.str() << "\n";
    return 1;
  }
  auto r = cf::report::write_report(*load.mission, dir, info);
  if (!r) {
    std::cerr << "cinefleet report: " << r.error().message << "\n";
    return 1;
  }
  std::cout << dir << "/report.json\n" << dir << "/report.png\n";
  return 0;
}
