#pragma once
// Shared helpers for tests: unique DDS domain ids, temporary folders, running real processes, waiting.
#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cf::test {

// A DDS domain id no other test process on this machine holds (an flock'ed file per id), kept until exit.
int unique_domain_id();
// Another such id, each call a new one: for a test that runs two missions at once.
int another_domain_id();

// A fresh folder under /tmp, removed by the destructor unless CF_KEEP_TEST_DIRS is set.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

struct ProcessResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
  double seconds = 0.0;
};

// Starts a command in the background, its output to the file `log`; returns its pid. Stop it with
// stop_process (SIGTERM, SIGKILL after 3 s, reaped).
int start_process(const std::vector<std::string>& argv, const std::string& log);
void stop_process(int pid);

// Processes that each keep a core busy while it lives (a loaded host beside what a test measures).
class BusyLoops {
 public:
  explicit BusyLoops(int count);
  ~BusyLoops();
  BusyLoops(const BusyLoops&) = delete;
  BusyLoops& operator=(const BusyLoops&) = delete;

 private:
  std::vector<int> pids_;
};

// Runs a command (argv[0] a path) to completion, capturing its output; kills it after `timeout`.
ProcessResult run_process(const std::vector<std::string>& argv, std::chrono::seconds timeout);

// The processes of this machine whose command line gives each flag its value (e.g. {{"--domain", "7"}}:
// "--domain" followed by "7"), with their argument vectors: to find and kill one component of a run.
struct ProcessInfo {
  int pid = 0;
  int ppid = 0;  // its parent (a run's components are children of `cinefleet run`)
  std::vector<std::string> argv;
};
std::vector<ProcessInfo> processes_with(const std::map<std::string, std::string>& flags);
// The value after `flag` in argv, or empty.
std::string argument_after(const std::vector<std::string>& argv, const std::string& flag);

// The mission time now of the run a component belongs to (from its --epoch-ns and --rate).
double mission_time_of(const ProcessInfo& component);
// Waits until the run on `domain` (its drone1's components) reaches mission time `t`.
bool reach_mission_time(int domain, double t, std::chrono::seconds timeout = std::chrono::seconds(60));

// Polls `condition` until it holds or `timeout` passes.
bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout);

std::string bin(const std::string& name);    // path of build/bin/NAME
std::string source(const std::string& rel);  // path in the source tree
std::string read_file(const std::string& path);

// A mission in the source tree flown by `cinefleet run` in one process at 4x (how the shots' tests fly):
// its exit code, its output and, when it exited 0, its report.json's text.
struct FlownMission {
  int exit_code = -1;
  std::string output;
  std::string report_json;
};
FlownMission fly_in_one_process_at_4x(const std::string& mission, const TempDir& out,
                                      const std::vector<std::string>& extra_args = {});
// The same at another clock rate.
// `domain`: the DDS domain, -1 for this process's (unique_domain_id()).
FlownMission fly_in_one_process(const std::string& mission, const TempDir& out, double speed,
                                const std::vector<std::string>& extra_args = {}, int domain = -1);
// tests/missions/contingency_battery.yaml (drone1's shot "tower" from GO at t=55 to 80) with drone1's
// battery fault replaced by `fault` (a YAML item, "{at: 65, gps_loss: 1000}"; empty: no fault).
std::string contingency_mission_with_fault(const std::string& fault);
// The seconds from the request to `drone`'s emergency that `cinefleet alarm` printed ("drone1 in emergency
// 0.21 s after the request"), or a negative number when it printed none.
double alarm_latency(const std::string& alarm_output, const std::string& drone);
// The last line of `output` that is a JSON object: a test tool's result among its log lines.
std::string last_json_line(const std::string& output);
// Every line holding `needle` in the component logs of a run's `logs` directory, each after its file's
// name: why a run went wrong, for a failure message.
std::string log_lines_with(const std::string& logs_dir, const std::string& needle);

// One row of the simulator's truth_drones.csv or truth_targets.csv: time, id and horizontal position.
struct TruthRow {
  double t = 0.0;
  std::string id;
  double x = 0.0, y = 0.0, z = 0.0;
};
std::vector<TruthRow> truth_rows(const std::string& csv_text);
// The drones' ground truth in a run's output folder: truth_drones.csv (one simulator for the fleet) or
// every truth_drones-ID.csv (a simulator per drone: the composed layouts, several hosts), by time.
std::vector<TruthRow> drone_truth_rows(const std::string& out_dir);
void write_file(const std::string& path, const std::string& text);

}  // namespace cf::test
