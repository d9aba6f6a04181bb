#include "run_command.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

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
#include "cf/common/mission_loader.hpp"
#include "cf/common/mission_xml_import.hpp"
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
  const auto settings = route_settings(mission, sets);
  if (!settings) {
    std::cerr << "cinefleet run: " << settings.error().message << "; nothing was started\n";
    return 1;
  }
  const int domain = o.domain >= 0 ? o.domain : reserve_domain(1, 99);
  if (domain < 0) {
    std::cerr << "cinefleet run: no free DDS domain id\n";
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
  const auto launches =
      host_components(mission, o.host, {mission_abs, out, o.manual_events, serves_discovery, !o.security_dir.empty()});
  if (!launches) {
    std::cerr << "cinefleet run: " << launches.error().message << "; nothing was started\n";
    return 1;
  }
  const bool controls = std::any_of(launches->begin(), launches->end(),
                                    [](const ComponentLaunch& c) { return c.exe == "mission-controller"; });

  // 2. Every component its own process, sharing the mission clock (by default the epoch is a little
  //    ahead, so all are up by mission time 0).
  // With DDS Security every participant loads and checks its PKI and authenticates with every other
  // (DH-2048 per pair) before its endpoints match: give them longer.
  const std::int64_t lead = o.security_dir.empty() ? 1'500'000'000 : 5'000'000'000;
  const std::int64_t epoch = o.epoch_ns != 0 ? o.epoch_ns : wall_now_ns() + lead;
  std::vector<std::string> common{"--domain", std::to_string(domain), "--epoch-ns", std::to_string(epoch),
                                  "--rate",   std::to_string(o.speed)};
  if (!o.profiles_file.empty()) common.insert(common.end(), {"--set", "dds.profiles_file=" + o.profiles_file});
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  const std::string security =
      o.security_dir.empty() ? std::string() : std::filesystem::absolute(o.security_dir).string();
  ProcessGroup group;
  bool started = true;
  for (const auto& c : *launches) {
    std::vector<std::string> argv{o.bin_dir + "/cinefleet-" + c.exe};
    argv.insert(argv.end(), common.begin(), common.end());
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    const auto set = settings->arguments(c.exe, c.drone);
    argv.insert(argv.end(), set.begin(), set.end());
    if (!security.empty()) {
      argv.insert(argv.end(),
                  {"--set", "dds.security.dir=" + security, "--set", "dds.security.identity=" + security_identity(c)});
    }
    started = started && group.spawn(c.name, argv, out + "/logs/" + c.name + ".log");
  }
  std::cout << "cinefleet run: mission " << mission.id << (one_host ? "" : ", host " + o.host) << " on DDS domain "
            << domain << ", speed " << o.speed << "x, " << group.children().size() << " processes, output in " << out
            << std::endl;
  if (!started) {
    std::cerr << "cinefleet run: cannot start the components from " << o.bin_dir << "\n";
    return 1;
  }

  // 3. Follow the mission until it ends, a component dies, or the time runs out.
  std::string error;
  DdsOptions watch_dds{domain, {}, {}};
  if (!o.host_file.empty()) (void)apply_host_file(o.host_file, watch_dds);  // read once already, above
  if (!o.profiles_file.empty()) watch_dds.profiles_file = o.profiles_file;
  watch_dds.security_dir = security;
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
      const auto launch =
          std::find_if(launches->begin(), launches->end(), [&](const ComponentLaunch& l) { return l.name == c.name; });
      const bool onboard = launch != launches->end() && !ends_the_run_when_it_dies(*launch);
      std::cerr << "cinefleet run: " << c.name << " exited with code " << c.exit_code
                << (onboard ? " (on board: the mission goes on without it)" : "") << "; its log ends:\n"
                << tail(c.log, 8);
      died = died || !onboard;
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
  for (const auto& c : group.children()) {
    if (c.exit_code != 0 && final_state != "component-exited") {
      std::cerr << "cinefleet run: " << c.name << " ended with code " << c.exit_code << "\n";
    }
  }

  if (!controls) {
    std::cout << "cinefleet run: host " << o.host << ": mission " << final_state << " after "
              << static_cast<int>(mission_time) << " s of mission time" << std::endl;
    return final_state == "completed" && killed.empty() ? 0 : 1;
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
  return final_state == "completed" && killed.empty() ? 0 : 1;
}

}  // namespace cf::cli
