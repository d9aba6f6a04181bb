#include "cf/test/support.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace cf::test {

int another_domain_id() {
  // Start at a pid-dependent id so parallel tests rarely contend for the same lock.
  static int next = 0;
  const int first = 100 + static_cast<int>((getpid() + next++) % 120);
  for (int k = 0; k < 120; ++k) {
    const int id = 100 + (first - 100 + k) % 120;
    const std::string lock = "/tmp/cinefleet-domain-" + std::to_string(id) + ".lock";
    const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return id;  // the descriptor stays open (and locked) until exit
    ::close(fd);
  }
  return 99;
}

int unique_domain_id() {
  static const int held = another_domain_id();
  return held;
}

TempDir::TempDir() {
  std::string tmpl = "/tmp/cinefleet-test-XXXXXX";
  path_ = ::mkdtemp(tmpl.data());
}

TempDir::~TempDir() {
  if (std::getenv("CF_KEEP_TEST_DIRS") == nullptr) std::filesystem::remove_all(path_);
}

namespace {
// In a forked child: stdout and stderr to `fd`, then argv (never returns).
[[noreturn]] void exec_with_output(const std::vector<std::string>& argv, int fd) {
  ::dup2(fd, 1);
  ::dup2(fd, 2);
  ::close(fd);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  ::execv(args[0], args.data());
  std::_Exit(127);
}
}  // namespace

int start_process(const std::vector<std::string>& argv, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Nothing to read: a process that would take a terminal's input (PX4's shell) gets none.
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, 0);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    exec_with_output(argv, fd >= 0 ? fd : 2);
  }
  return pid;
}

void stop_process(int pid) {
  ::kill(pid, SIGTERM);
  for (int i = 0; i < 150; ++i) {
    if (::waitpid(pid, nullptr, WNOHANG) == pid) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

BusyLoops::BusyLoops(int count) {
  for (int i = 0; i < count; ++i) pids_.push_back(start_process({"/bin/sh", "-c", "while :; do :; done"}, "/dev/null"));
}

BusyLoops::~BusyLoops() {
  for (const int pid : pids_) stop_process(pid);
}

ProcessResult run_process(const std::vector<std::string>& argv, std::chrono::seconds timeout) {
  ProcessResult result;
  int pipefd[2];
  if (::pipe(pipefd) != 0) return result;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(pipefd[0]);
    exec_with_output(argv, pipefd[1]);
  }
  ::close(pipefd[1]);
  ::fcntl(pipefd[0], F_SETFL, O_NONBLOCK);
  std::array<char, 4096> buf{};
  int status = 0;
  bool exited = false;
  while (!exited) {
    ssize_t n;
    while ((n = ::read(pipefd[0], buf.data(), buf.size())) > 0)
      result.output.append(buf.data(), static_cast<size_t>(n));
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    if (std::chrono::steady_clock::now() - start > timeout) {
      ::kill(pid, SIGTERM);
      std::this_thread::sleep_for(std::chrono::seconds(3));
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      result.output += "\n[test support: killed after timeout]\n";
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ssize_t n;
  while ((n = ::read(pipefd[0], buf.data(), buf.size())) > 0) result.output.append(buf.data(), static_cast<size_t>(n));
  ::close(pipefd[0]);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

std::string bin(const std::string& name) {
  return std::string(CF_BIN_DIR) + "/" + name;
}
std::string source(const std::string& rel) {
  return std::string(CF_SOURCE_DIR) + "/" + rel;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

}  // namespace cf::test

namespace cf::test {

std::vector<TruthRow> truth_rows(const std::string& csv_text) {
  std::istringstream in(csv_text);
  std::string line;
  std::getline(in, line);  // header: t,<drone|target>,x,y,z,...
  std::vector<TruthRow> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string t, id, x, y, z;
    std::getline(row, t, ',');
    std::getline(row, id, ',');
    std::getline(row, x, ',');
    std::getline(row, y, ',');
    std::getline(row, z, ',');
    out.push_back({std::stod(t), id, std::stod(x), std::stod(y), std::stod(z)});
  }
  return out;
}

std::vector<TruthRow> drone_truth_rows(const std::string& out_dir) {
  std::vector<TruthRow> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(out_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("truth_drones", 0) != 0 || entry.path().extension() != ".csv") continue;
    auto rows = truth_rows(read_file(entry.path().string()));
    out.insert(out.end(), rows.begin(), rows.end());
  }
  std::stable_sort(out.begin(), out.end(), [](const TruthRow& a, const TruthRow& b) { return a.t < b.t; });
  return out;
}

namespace {
// A /proc file's text, empty if the process has gone meanwhile (libstdc++'s streams throw on the read
// error a vanished process's file gives).
std::string proc_file(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return {};
  std::string text;
  std::array<char, 4096> buf{};
  ssize_t n;
  while ((n = ::read(fd, buf.data(), buf.size())) > 0) text.append(buf.data(), static_cast<std::size_t>(n));
  ::close(fd);
  return text;
}
}  // namespace

std::vector<ProcessInfo> processes_with(const std::map<std::string, std::string>& flags) {
  std::vector<ProcessInfo> out;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    ProcessInfo p;
    p.pid = std::stoi(name);
    std::istringstream cmdline(proc_file(entry.path() / "cmdline"));
    for (std::string arg; std::getline(cmdline, arg, '\0');) p.argv.push_back(arg);
    const std::string line = proc_file(entry.path() / "stat");
    const auto after_name = line.rfind(')');  // the name may hold spaces and parentheses
    if (after_name != std::string::npos) {
      std::istringstream fields(line.substr(after_name + 1));
      std::string state;
      fields >> state >> p.ppid;
    }
    const bool all = std::all_of(flags.begin(), flags.end(),
                                 [&](const auto& f) { return argument_after(p.argv, f.first) == f.second; });
    if (all && !p.argv.empty()) out.push_back(p);
  }
  return out;
}

std::string argument_after(const std::vector<std::string>& argv, const std::string& flag) {
  const auto it = std::find(argv.begin(), argv.end(), flag);
  return it != argv.end() && std::next(it) != argv.end() ? *std::next(it) : std::string();
}

double mission_time_of(const ProcessInfo& component) {
  const double epoch_s = std::stod(argument_after(component.argv, "--epoch-ns")) * 1e-9;
  const double rate = std::stod(argument_after(component.argv, "--rate"));
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return (std::chrono::duration<double>(now).count() - epoch_s) * rate;
}

bool reach_mission_time(int domain, double t, std::chrono::seconds timeout) {
  return wait_until(
      [&] {
        // Any of the run's components: each has the mission clock's epoch and rate on its command line.
        for (const auto& p : processes_with({{"--domain", std::to_string(domain)}})) {
          if (std::find(p.argv.begin(), p.argv.end(), "--epoch-ns") != p.argv.end()) return mission_time_of(p) >= t;
        }
        return false;
      },
      timeout);
}

std::string contingency_mission_with_fault(const std::string& fault) {
  std::string text = read_file(source("tests/missions/contingency_battery.yaml"));
  const std::string battery = "sim: {faults: [{at: 65, battery: 0.10}]}";
  const auto at = text.find(battery);
  if (at == std::string::npos) return {};
  text.replace(at, battery.size(), fault.empty() ? "sim: {}" : "sim: {faults: [" + fault + "]}");
  return text;
}

double alarm_latency(const std::string& alarm_output, const std::string& drone) {
  const std::string prefix = drone + " in emergency ";
  std::istringstream lines(alarm_output);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(prefix, 0) != 0 || line.find(" s after the request") == std::string::npos) continue;
    try {
      return std::stod(line.substr(prefix.size()));
    } catch (const std::exception&) {
      return -1.0;
    }
  }
  return -1.0;
}

std::string last_json_line(const std::string& output) {
  std::string last;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line.front() == '{') last = line;
  }
  return last;
}

std::string log_lines_with(const std::string& logs_dir, const std::string& needle) {
  std::vector<std::filesystem::path> logs;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(logs_dir, ec)) logs.push_back(e.path());
  std::sort(logs.begin(), logs.end());
  std::string found;
  for (const auto& path : logs) {
    std::istringstream lines(read_file(path.string()));
    for (std::string line; std::getline(lines, line);) {
      if (line.find(needle) != std::string::npos) found += path.filename().string() + ": " + line + "\n";
    }
  }
  return found;
}

FlownMission fly_in_one_process_at_4x(const std::string& mission, const TempDir& out,
                                      const std::vector<std::string>& extra_args) {
  return fly_in_one_process(mission, out, 4.0, extra_args);
}

FlownMission fly_in_one_process(const std::string& mission, const TempDir& out, double speed,
                                const std::vector<std::string>& extra_args, int domain) {
  std::ostringstream rate;
  rate << speed;
  std::vector<std::string> argv{bin("cinefleet"), "run",
                                "--no-record",    source(mission),
                                "--layout",       "single",
                                "--speed",        rate.str(),
                                "--domain",       std::to_string(domain < 0 ? unique_domain_id() : domain),
                                "--out",          out.path(),
                                "--timeout",      "300"};
  argv.insert(argv.end(), extra_args.begin(), extra_args.end());
  // Each run gets three times its mission's minutes at 4x (a minute at 4x is 15 s of wall time).
  const auto r = run_process(argv, std::chrono::seconds(static_cast<int>(180.0 * 4.0 / std::min(speed, 4.0))));
  FlownMission f{r.exit_code, r.output, ""};
  if (r.exit_code == 0) f.report_json = read_file(out.file("report.json"));
  return f;
}

}  // namespace cf::test
