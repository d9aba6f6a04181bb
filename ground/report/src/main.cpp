// cinefleet-report: a run's report.json and report.png from its output folder, or from a recording of
// it. Its own executable so that the cinefleet command, which the director's alarm runs, does not load
// OpenCV's hundred and more libraries (0.15 s of every command's start); `cinefleet run` and
// `cinefleet report` run this.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "cf/common/mission/mission_loader.hpp"
#include "cf/report/report.hpp"
#include "recording_input.hpp"

namespace {

namespace fs = std::filesystem;
using cf::report::PathSource;

// DIR for a recording's report: --out, else beside the recording (run.mcap -> run-report/).
std::string report_dir_of(const std::string& mcap, const std::string& out) {
  if (!out.empty()) return out;
  const fs::path p(mcap);
  return (p.parent_path() / (p.stem().string() + "-report")).string();
}

// A run's folder: the simulator's truth of the drones where it has it; else (real vehicles) their
// telemetry from the run's recording; else the mission's course alone, without figures.
int report_of_folder(const cf::Mission& mission, const std::string& dir, const cf::report::RunInfo& info) {
  std::optional<cf::report::Truth> paths;
  if (!cf::report::has_truth(dir)) {
    const std::string mcap = dir + "/run.mcap";
    if (fs::exists(mcap)) {
      auto run = cf::report::read_recorded_run(mcap, PathSource::Telemetry);
      if (!run) {
        std::cerr << "cinefleet report: " << run.error().message << "\n";
        return 1;
      }
      std::cerr << "cinefleet report: no simulator truth of the drones in " << dir << ": measured from "
                << run->paths_from << " (" << mcap << ")\n";
      paths = std::move(run->truth);
    } else {
      std::cerr << "cinefleet report: no simulator truth of the drones and no recording in " << dir
                << ": the shots are not measured\n";
      paths.emplace();
      paths->measured_from = {};
    }
  }
  cf::report::RunInfo run_info = info;
  run_info.ground_truth = !paths.has_value();
  auto r = cf::report::write_report(mission, dir, run_info, paths ? &*paths : nullptr);
  if (!r) {
    std::cerr << "cinefleet report: " << r.error().message << "\n";
    return 1;
  }
  std::cout << dir << "/report.json\n" << dir << "/report.png\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "cinefleet-report: rebuild report.json and report.png of a run, from its output folder or from "
      "a recording of it (FILE.mcap)",
      "cinefleet-report");
  std::string mission_file, source, out;
  cf::report::RunInfo info;
  app.add_option("mission", mission_file, "mission file (YAML, or the original's XML)")->required();
  app.add_option("source", source, "the run's output folder (mission_log.json, truth_*.csv), or a recording (.mcap)")
      ->required();
  app.add_option("--out", out, "where a recording's report goes (default: beside it, NAME-report/)");
  app.add_option("--speed", info.speed, "the run's clock rate");
  app.add_option("--wall-seconds", info.wall_seconds, "how long the run took");
  app.add_option("--mission-seconds", info.mission_seconds, "the mission time it ended at");
  app.add_option("--final-state", info.final_state, "the mission's last state");
  app.add_option("--domain", info.domain, "the run's DDS domain");
  std::string paths = "auto";
  app.add_option("--paths", paths,
                 "a recording's paths: auto (the simulator's truth where recorded), truth, or telemetry (the "
                 "drones' own: what a real flight has)")
      ->check(CLI::IsMember({"auto", "truth", "telemetry"}));
  CLI11_PARSE(app, argc, argv);
  const auto load = cf::load_mission_file(mission_file);
  if (!load.mission) {
    for (const auto& d : load.diagnostics) std::cerr << d.str() << "\n";
    return 1;
  }
  if (fs::path(source).extension() != ".mcap") return report_of_folder(*load.mission, source, info);
  const PathSource from = paths == "truth" ? PathSource::Truth : paths == "telemetry" ? PathSource::Telemetry
                                                                                      : PathSource::Auto;
  const auto run = cf::report::read_recorded_run(source, from);
  if (!run) {
    std::cerr << "cinefleet report: " << run.error().message << "\n";
    return 1;
  }
  if (run->log.value("mission", "") != load.mission->id) {
    std::cerr << "cinefleet report: " << source << " is a recording of mission '" << run->log.value("mission", "")
              << "', not of " << mission_file << " ('" << load.mission->id << "')\n";
    return 1;
  }
  const std::string dir = report_dir_of(source, out);
  fs::create_directories(dir);
  std::cerr << "cinefleet report: paths from " << run->paths_from
            << (run->undecodable > 0 ? "; " + std::to_string(run->undecodable) + " samples did not decode, skipped"
                                     : "")
            << "\n";
  auto r = cf::report::write_report(*load.mission, run->log, run->truth, run->info, dir);
  if (!r) {
    std::cerr << "cinefleet report: " << r.error().message << "\n";
    return 1;
  }
  std::cout << dir << "/report.json\n" << dir << "/report.png\n";
  return 0;
}
