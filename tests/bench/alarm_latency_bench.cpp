// How long the director's abort takes: `cinefleet alarm drone1` run against a flying mission, from the
// command's request to drone1's scheduler reporting the emergency (the time the command prints). Each
// round flies tests/missions/contingency_battery.yaml without its battery fault, sends the alarm at
// mission time --at and stops the run. Idle and loaded rounds (busy loops beside the mission) alternate,
// so both conditions are measured side by side in one run. The mission, the busy loops and the alarm each
// run in a session of their own, as on a ground station where they are started from different terminals
// (Linux's autogroup shares the CPU between sessions); --shared-session puts them all in the bench's.
// Usage (docs/benchmarks.md):
//   cinefleet-alarm-bench [--runs 20] [--busy 2] [--speed 1] [--at 20] [--shared-session]
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>
#include <vector>

#include "cf/test/support.hpp"

namespace {

using cf::test::bin;

// Busy loops, each its own process, until the object goes.
class BusyLoops {
 public:
  BusyLoops(int n, bool own_session) {
    for (int i = 0; i < n; ++i) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the bench
        if (own_session) ::setsid();
        volatile unsigned long spins = 0;
        for (;;) spins = spins + 1;
      }
      pids_.push_back(pid);
    }
  }
  ~BusyLoops() {
    for (const pid_t pid : pids_) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
  BusyLoops(const BusyLoops&) = delete;
  BusyLoops& operator=(const BusyLoops&) = delete;

 private:
  std::vector<pid_t> pids_;
};

struct Round {
  double latency = -1.0;  // seconds, request to drone1's emergency; negative: none printed
  std::string failure;
};

std::vector<std::string> in_session(std::vector<std::string> argv, bool own_session) {
  if (own_session) argv.insert(argv.begin(), {"/usr/bin/setsid", "--wait"});
  return argv;
}

Round one_round(double speed, double at, int busy, double slow, bool own_sessions) {
  const BusyLoops load(busy, own_sessions);
  const cf::test::TempDir dir;
  const int domain = cf::test::unique_domain_id();
  const std::string mission = dir.file("no_fault.yaml");
  cf::test::write_file(mission, cf::test::contingency_mission_with_fault(""));
  const int run = cf::test::start_process(
      in_session({bin("cinefleet"), "run", mission, "--speed", std::to_string(speed), "--domain",
                  std::to_string(domain), "--out", dir.file("out"), "--timeout", "300"},
                 own_sessions),
      dir.file("run.log"));
  Round r;
  if (!cf::test::reach_mission_time(domain, at, std::chrono::seconds(120))) {
    r.failure = "the run never reached t=" + std::to_string(at);
  } else {
    const auto alarm =
        cf::test::run_process(in_session({bin("cinefleet"), "alarm", "drone1", "--message", "bench", "--trace",
                                          "--timeout", "10", "--domain", std::to_string(domain)},
                                         own_sessions),
                              std::chrono::seconds(20));
    r.latency = cf::test::alarm_latency(alarm.output, "drone1");
    if (r.latency < 0 || alarm.exit_code != 0) r.failure = "cinefleet alarm: " + alarm.output;
    if (r.latency > slow) std::cout << "a slow round's timeline:\n" << alarm.output;
  }
  cf::test::stop_process(run);
  return r;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  // Nearest rank: with 20 rounds, p99 is the slowest one.
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cinefleet alarm latency, request to emergency, on an idle and a loaded machine"};
  int runs = 20, busy = 2;
  double speed = 1.0, at = 20.0, slow = 1.0;
  bool loaded_only = false, shared_session = false;
  app.add_option("--runs", runs, "rounds per condition")->default_val(20);
  app.add_option("--busy", busy, "busy loops beside the mission in the loaded rounds")->default_val(2);
  app.add_option("--speed", speed, "the mission clock's speed")->default_val(1.0);
  app.add_option("--at", at,
                 "mission time of the request (drone1 flies to tower from take-off; tower runs from 55 to 80)")
      ->default_val(20.0);
  app.add_flag("--shared-session", shared_session, "the mission, busy loops and alarm in the bench's own session");
  app.add_option("--slow", slow, "print the command's timeline of rounds slower than this (s)")->default_val(1.0);
  app.add_flag("--loaded-only", loaded_only, "loaded rounds only");
  CLI11_PARSE(app, argc, argv);

  std::vector<double> idle, loaded;
  int failures = 0;
  for (int i = 0; i < runs; ++i) {
    for (const int b : {0, busy}) {
      if (loaded_only && b == 0) continue;
      const Round r = one_round(speed, at, b, slow, !shared_session);
      std::printf("round %2d %-6s %s\n", i + 1, b == 0 ? "idle" : "loaded",
                  r.failure.empty() ? (std::to_string(r.latency) + " s").c_str() : r.failure.c_str());
      std::fflush(stdout);
      if (!r.failure.empty()) {
        ++failures;
        continue;
      }
      (b == 0 ? idle : loaded).push_back(r.latency);
    }
  }
  std::printf("\nspeed %gx, request at t=%g s, %s\n", speed, at, shared_session ? "one session" : "a session each");
  std::printf("\n| machine | rounds | p50 s | p99 s | max s |\n|---|---|---|---|---|\n");
  for (const auto& [name, v] : {std::pair{"idle", &idle}, std::pair{"loaded", &loaded}}) {
    std::printf("| %s | %zu | %.3f | %.3f | %.3f |\n", name, v->size(), quantile(*v, 0.5), quantile(*v, 0.99),
                v->empty() ? -1.0 : *std::max_element(v->begin(), v->end()));
  }
  std::printf("loaded / idle p50: %.2f; %d rounds failed\n", quantile(loaded, 0.5) / quantile(idle, 0.5), failures);
  return failures == 0 ? 0 : 1;
}
