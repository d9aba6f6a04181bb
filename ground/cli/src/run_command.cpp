#include "run_command.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <thread>

#include "cf/common/clock.hpp"
#include "cf/common/mission/mission_loader.hpp"
#include "cf/common/mission/mission_xml_import.hpp"
#include "dds_tools.hpp"
#include "host_layout.hpp"
#include "process_group.hpp"
#include "run_settings.hpp"

namespace cf::cli {
namespace {

std::atomic<bool> g_interrupted{false};  // set from the signal handler only
void on_signal(int) {
  g_interrupted = true;
}

std::string timestamp() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&t));
  return buf;
}

std::string tail(const std::string& file, std::size_t lines) {
  std::ifstream in(file);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += "    " + all[i] + "\n";
  return out;
}

struct RunFigures {
  double wall_seconds = 0.0;
  double mission_seconds = 0.0;
  std::string final_state;
  int domain = -1;
};

// Runs cinefleet-report on the run's folder (its list of files goes unprinted: the run says where the
// report is); its exit code, 127 when it cannot be started.
int write_report(const RunOptions& o, const std::string& mission_file, const std::string& out, const RunFigures& f) {
  std::vector<std::string> argv{o.bin_dir + "/cinefleet-report",
                                mission_file,
                                out,
                                "--speed",
                                std::to_string(o.speed),
                                "--wall-seconds",
                                std::to_string(f.wall_seconds),
                                "--mission-seconds",
                                std::to_string(f.mission_seconds),
                                "--final-state",
                                f.final_state,
                                "--domain",
                                std::to_string(f.domain)};
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 1);
    std::vector<char*> args;
    args.reserve(argv.size() + 1);
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    std::_Exit(127);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// What every process of a run is started with.
struct SpawnContext {
  std::string bin_dir;
  std::string out;
  std::vector<std::string> clock;  // --domain, --epoch-ns, --rate
  std::vector<std::string> sets;   // for every component (the QoS file)
  const RunSettings* settings = nullptr;
  std::string security;  // the PKI folder, or empty
};

// OUT/run.mcap, or run-2.mcap ... when a restarted ground host's run left one there already.
std::string recording_file(const std::string& out) {
  std::string file = out + "/run.mcap";
  for (int n = 2; std::filesystem::exists(file); ++n) file = out + "/run-" + std::to_string(n) + ".mcap";
  return file;
}

// `cinefleet record` on the run's domain, with the run's DDS settings; on a ground host of several, only
// what crosses the link (the drones' on-board streams stay on board).
std::vector<std::string> recorder_arguments(const RunOptions& o, const SpawnContext& spawn, int domain,
                                            const std::string& file, bool one_host) {
  std::vector<std::string> argv{o.bin_dir + "/cinefleet", "record", "-o", file, "--domain", std::to_string(domain)};
  if (!o.host_file.empty()) argv.insert(argv.end(), {"--host-file", o.host_file});
  if (!o.profiles_file.empty()) argv.insert(argv.end(), {"--qos", o.profiles_file});
  if (!spawn.security.empty()) argv.insert(argv.end(), {"--secure", spawn.security, "--identity", "ground"});
  if (!one_host) argv.emplace_back("--link-only");
  return argv;
}

// The dashboard's address (with its token, when it has one) as it prints it once it listens, or empty:
// no dashboard, or none within 10 s.
std::string dashboard_address(const std::vector<ComponentLaunch>& launches, const std::string& out) {
  const bool runs = std::any_of(launches.begin(), launches.end(), [](const auto& c) { return c.exe == "dashboard"; });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (runs && std::chrono::steady_clock::now() < deadline) {
    std::ifstream log(out + "/logs/dashboard.log");
    for (std::string line; std::getline(log, line);) {
      if (line.rfind("dashboard: http", 0) == 0) return line;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return runs ? "cinefleet run: the dashboard did not say where it listens (logs/dashboard.log)" : "";
}

// A component's own arguments: its launch's, the run's settings for it, its DDS Security identity.
std::vector<std::string> component_arguments(const ComponentLaunch& c, const SpawnContext& s) {
  std::vector<std::string> argv = s.sets;
  argv.insert(argv.end(), c.args.begin(), c.args.end());
  const auto set = s.settings->arguments(c.exe, c.drone);
  argv.insert(argv.end(), set.begin(), set.end());
  if (!s.security.empty()) {
    argv.insert(argv.end(),
                {"--set", "dds.security.dir=" + s.security, "--set", "dds.security.identity=" + security_identity(c)});
  }
  return argv;
}

// A component alone runs its own executable; several run in cinefleet-host, each logging where it would
// alone (logs/NAME.log), the host itself in logs/PROCESS.log.
std::vector<std::string> process_arguments(const ProcessLaunch& p, const SpawnContext& s) {
  if (p.components.size() == 1) {
    const auto& c = p.components.front();
    std::vector<std::string> argv{s.bin_dir + "/cinefleet-" + c.exe};
    argv.insert(argv.end(), s.clock.begin(), s.clock.end());
    const auto own = component_arguments(c, s);
    argv.insert(argv.end(), own.begin(), own.end());
    return argv;
  }
  std::vector<std::string> argv{s.bin_dir + "/cinefleet-host"};
  argv.insert(argv.end(), s.clock.begin(), s.clock.end());
  argv.insert(argv.end(), {"--name", p.name});
  for (const auto& c : p.components) {
    argv.insert(argv.end(), {"--component", c.exe, "--as", c.name, "--log-file", s.out + "/logs/" + c.name + ".log"});
    if (!c.thread.empty()) argv.insert(argv.end(), {"--thread", c.thread});
    const auto own = component_arguments(c, s);
    argv.insert(argv.end(), own.begin(), own.end());
  }
  return argv;
}

// The layout asked for (--layout, else the host file's launch.layout, else processes) and the
// components kept apart (--apart and launch.apart).
Status choose_layout(const RunOptions& o, const RunSettings& settings, Layout& layout,
                     std::vector<std::string>& apart) {
  std::string name = o.layout;
  if (name.empty()) {
    const auto it = settings.launch.find("layout");
    name = it == settings.launch.end() ? "processes" : YAML::Load(it->second).as<std::string>();
  }
  auto parsed = parse_layout(name);
  if (!parsed) return parsed.error();
  layout = *parsed;
  apart = o.apart;
  if (const auto it = settings.launch.find("apart"); it != settings.launch.end()) {
    try {
      for (const auto& a : YAML::Load(it->second).as<std::vector<std::string>>()) apart.push_back(a);
    } catch (const YAML::Exception&) {
      return make_error("launch.apart: expected a list of components, e.g. [shot-executor]");
    }
  }
  return {};
}

// One participant has one identity: under DDS Security a process may host only one host's components.
Status check_identities(const std::vector<ProcessLaunch>& processes) {
  for (const auto& p : processes) {
    for (const auto& c : p.components) {
      if (security_identity(c) != security_identity(p.components.front())) {
        return make_error("with --secure, process " + p.name + " would host " +
                          security_identity(p.components.front()) + "'s and " + security_identity(c) +
                          "'s components (one identity per participant): use " + "--layout per-drone or processes");
      }
    }
  }
  return {};
}

}  // namespace

int reserve_domain(int first, int last) {
  for (int id = first; id <= last; ++id) {
    const std::string lock = "/tmp/cinefleet-domain-" + std::to_string(id) + ".lock";
    const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return id;  // the descriptor stays open until exit
    ::close(fd);
  }
  return -1;
}

int run_command(const RunOptions& o) {
  // 1. Nothing starts unless the mission is valid.
  const auto load = load_mission_file(o.mission);
  if (!load.mission) {
    for (const auto& d : load.diagnostics) std::cerr << d.str() << "\n";
    std::cerr << "cinefleet run: " << o.mission << " is invalid; nothing was started\n";
    return 1;
  }
  const Mission& mission = *load.mission;
  const bool one_host = o.host == kAllHosts;
  if (!one_host && (o.domain < 0 || o.epoch_ns == 0)) {
    std::cerr << "cinefleet run --host " << o.host
              << ": a host of several needs --domain and --epoch-ns, the same on every host; nothing was started\n";
    return 1;
  }
  std::vector<std::string> sets;
  if (!o.host_file.empty()) {
    auto from_file = host_file_settings(o.host_file);
    if (!from_file) {
      std::cerr << "cinefleet run: " << from_file.error().message << "; nothing was started\n";
      return 1;
    }
    sets = *from_file;
  }
  sets.insert(sets.end(), o.settings.begin(), o.settings.end());
  auto settings = route_settings(mission, sets);
  if (!settings) {
    std::cerr << "cinefleet run: " << settings.error().message << "; nothing was started\n";
    return 1;
  }
  Layout layout = Layout::Processes;
  std::vector<std::string> apart;
  if (auto st = choose_layout(o, *settings, layout, apart); !st) {
    std::cerr << "cinefleet run: " << st.error().message << "; nothing was started\n";
    return 1;
  }
  const int domain = o.domain >= 0 ? o.domain : reserve_domain(1, 99);
  if (domain < 0) {
    std::cerr << "cinefleet run: no free DDS domain id\n";
    return 1;
  }
  if (auto st = serve_autopilots_over_mavlink(mission, domain, *settings); !st) {
    std::cerr << "cinefleet run: " << st.error().message << "; nothing was started\n";
    return 1;
  }
  const std::string out = o.out_dir.empty() ? "out/" + mission.id + "-" + timestamp() : o.out_dir;
  std::filesystem::create_directories(out + "/logs");
  if (one_host) {
    std::ofstream last("/tmp/cinefleet-last-domain");
    last << domain << "\n";
  }
  std::string mission_abs = std::filesystem::absolute(o.mission).string();
  if (is_mission_xml(o.mission)) {
    // The components fly the converted mission, kept beside the report (what was flown).
    std::ifstream in(o.mission);
    const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto imported = import_multidrone_xml(xml, o.mission, XmlImportOptions{});
    mission_abs = std::filesystem::absolute(out + "/mission" + (one_host ? "" : "-" + o.host) + ".yaml").string();
    std::ofstream(mission_abs) << *imported.yaml;
    for (const auto& n : imported.notes) std::cout << "cinefleet run: import note: " << n << "\n";
  }
  const bool serves_discovery = settings->by_component.count("discovery-server") != 0;
  // A simulator per drone where each must write only its own drone's topics (DDS Security), and in the
  // composed layouts, where each drone's simulator joins its stack's process (its 50 Hz samples never
  // leave it, and the simulators of a single process run on threads of their own).
  const bool simulator_per_drone = !o.security_dir.empty() || layout != Layout::Processes;
  const auto launches = host_components(
      mission, o.host, {mission_abs, out, o.manual_events, serves_discovery, simulator_per_drone, o.dashboard_port});
  if (!launches) {
    std::cerr << "cinefleet run: " << launches.error().message << "; nothing was started\n";
    return 1;
  }
  const bool controls = std::any_of(launches->begin(), launches->end(),
                                    [](const ComponentLaunch& c) { return c.exe == "mission-controller"; });

  const auto processes = group_into_processes(*launches, layout, apart);
  if (auto st = o.security_dir.empty() ? Status{} : check_identities(processes); !st) {
    std::cerr << "cinefleet run: " << st.error().message << "; nothing was started\n";
    return 1;
  }

  // 2. The processes of the layout, sharing the mission clock (by default the epoch is a little ahead, so
  //    all are up by mission time 0).
  // Each process loads its libraries, reads the mission and joins the domain first, so the lead grows with
  // the processes each core starts: on the 2-core VM the last of 21 (20 drones, per-drone layout) was up
  // 2.1 s after the start, and the ground, up after mission time 0, took itself for restarted. With DDS
  // Security every participant loads and checks its PKI and authenticates with every other (DH-2048 per
  // pair) before its endpoints match: give them longer.
  const std::int64_t cores = std::max(1U, std::thread::hardware_concurrency());
  const std::int64_t least = o.security_dir.empty() ? 1'500'000'000 : 5'000'000'000;
  const std::int64_t lead = std::max(least, 250'000'000 * static_cast<std::int64_t>(processes.size()) / cores);
  const std::int64_t epoch = o.epoch_ns != 0 ? o.epoch_ns : wall_now_ns() + lead;
  SpawnContext spawn;
  spawn.bin_dir = o.bin_dir;
  spawn.out = out;
  spawn.clock = {"--domain", std::to_string(domain), "--epoch-ns", std::to_string(epoch),
                 "--rate",   std::to_string(o.speed)};
  if (!o.profiles_file.empty()) spawn.sets = {"--set", "dds.profiles_file=" + o.profiles_file};
  spawn.settings = &*settings;
  spawn.security = o.security_dir.empty() ? std::string() : std::filesystem::absolute(o.security_dir).string();
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  // The recorder first, so it has matched the components when their first samples go out; stopped
  // after them, so it keeps their last (the mission log's final document, the last truth rows).
  ProcessGroup recorder;
  std::string recording;
  if (o.record && controls) {
    recording = recording_file(out);
    if (!recorder.spawn("recorder", recorder_arguments(o, spawn, domain, recording, one_host),
                        out + "/logs/recorder.log"))
      std::cerr << "cinefleet run: cannot start the recorder (" << o.bin_dir
                << "/cinefleet); the run goes on unrecorded\n";
  }
  ProcessGroup group;
  bool started = true;
  for (const auto& p : processes) {
    started = started && group.spawn(p.name, process_arguments(p, spawn), out + "/logs/" + p.name + ".log");
  }
  std::cout << "cinefleet run: mission " << mission.id << (one_host ? "" : ", host " + o.host) << " on DDS domain "
            << domain << ", speed " << o.speed << "x, " << launches->size() << " components in "
            << group.children().size() << " processes (layout " << to_string(layout) << "), output in " << out
            << std::endl;
  if (!started) {
    std::cerr << "cinefleet run: cannot start the components from " << o.bin_dir << "\n";
    return 1;
  }
  if (const auto address = dashboard_address(*launches, out); !address.empty()) std::cout << address << std::endl;

  // 3. Follow the mission until it ends, a component dies, or the time runs out.
  std::string error;
  DdsOptions watch_dds{domain, {}, {}};
  if (!o.host_file.empty()) (void)apply_host_file(o.host_file, watch_dds);  // read once already, above
  if (!o.profiles_file.empty()) watch_dds.profiles_file = o.profiles_file;
  watch_dds.security_dir = spawn.security;
  if (o.host != kAllHosts) watch_dds.security_identity = o.host;
  auto watch = MissionWatch::create(watch_dds, error);
  if (!watch) {
    std::cerr << "cinefleet run: " << error << "\n";
    return 1;
  }
  const ScaledClock clock(epoch, o.speed);
  const auto wall_start = std::chrono::steady_clock::now();
  std::string final_state = "timeout";
  std::string final_message;
  std::string last_shown;
  while (true) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (g_interrupted) {
      final_state = "interrupted";
      break;
    }
    bool died = false;
    for (const auto& c : group.poll()) {
      const auto process =
          std::find_if(processes.begin(), processes.end(), [&](const ProcessLaunch& p) { return p.name == c.name; });
      const bool onboard = process != processes.end() && !process->ends_the_run_when_it_dies();
      std::cerr << "cinefleet run: " << c.name << " exited with code " << c.exit_code
                << (onboard ? " (on board: the mission goes on without it)" : "") << "; its log ends:\n"
                << tail(c.log, 8);
      died = died || !onboard;
    }
    for (const auto& c : recorder.poll()) {
      std::cerr << "cinefleet run: the recorder exited with code " << c.exit_code
                << " (the run goes on unrecorded from here); its log ends:\n"
                << tail(c.log, 4);
    }
    if (died) {
      final_state = "component-exited";
      break;
    }
    if (auto s = watch->latest()) {
      const std::string shown = s->first + ": " + s->second;
      if (shown != last_shown) {
        std::cout << "  t=" << static_cast<int>(clock.now()) << " s  mission " << shown << std::endl;
        last_shown = shown;
      }
      if (s->first == "completed" || s->first == "failed") {
        final_state = s->first;
        final_message = s->second;
        break;
      }
    }
    if (clock.now() > o.timeout) break;
  }
  const double mission_time = clock.now();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // last log and truth rows
  watch.reset();
  const auto killed = group.stop_all(std::chrono::milliseconds(5000));
  for (const auto& k : killed) std::cerr << "cinefleet run: " << k << " did not stop on SIGTERM and was killed\n";
  // A process that died by a signal (an abort, a crash, a kill) fails the run, whatever the mission did.
  bool signalled = false;
  for (const auto& c : group.children()) {
    if (c.exit_code != 0 && final_state != "component-exited") {
      std::cerr << "cinefleet run: " << c.name << " ended with code " << c.exit_code
                << (c.exit_code > 128 ? " (signal " + std::to_string(c.exit_code - 128) + ")" : "") << "\n";
    }
    signalled = signalled || c.exit_code > 128;
  }
  const bool clean = killed.empty() && !signalled;
  // A recorder stopped by SIGTERM closes its file whole (summary and index).
  for (const auto& k : recorder.stop_all(std::chrono::milliseconds(5000)))
    std::cerr << "cinefleet run: " << k << " did not stop on SIGTERM and was killed: `cinefleet record --recover` "
              << recording << " reads what it wrote\n";

  if (!controls) {
    std::cout << "cinefleet run: host " << o.host << ": mission " << final_state << " after "
              << static_cast<int>(mission_time) << " s of mission time" << std::endl;
    return final_state == "completed" && clean ? 0 : 1;
  }

  // 4. The report, from the mission, the mission log and the simulators' ground truth.
  if (const int code = write_report(o, mission_abs, out, RunFigures{wall, mission_time, final_state, domain});
      code != 0) {
    std::cerr << "cinefleet run: report failed (cinefleet-report ended with code " << code << ")\n";
    return 1;
  }
  std::cout << "cinefleet run: mission " << final_state << (final_message.empty() ? "" : " (" + final_message + ")")
            << " in " << static_cast<int>(mission_time) << " s of mission time, " << std::fixed << std::setprecision(1)
            << wall << " s wall\n"
            << "report: " << out << "/report.json and " << out << "/report.png" << std::endl;
  if (!recording.empty() && std::filesystem::exists(recording))
    std::cout << "recording: " << recording << " (cinefleet info / replay / report MISSION " << recording << ")"
              << std::endl;
  if (!clean) std::cout << "cinefleet run: the run fails: a process did not stop cleanly (above)" << std::endl;
  return final_state == "completed" && clean ? 0 : 1;
}

}  // namespace cf::cli
