// The latency cost of DDS Security: round trips between the ground (writes an event) and drone1 (answers
// with its fleet state), two processes over loopback UDP, without and with security (every topic
// ENCRYPTed), measured side by side in one run. Usage (docs/security.md):
//   cinefleet-security-bench --pki DIR [--rounds N]
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <thread>

#include "cf/components/endpoints.hpp"

namespace {

namespace msg = cf::msg;

cf::Participant::Options options(int domain, const std::string& pki, const std::string& identity) {
  cf::Participant::Options o;
  o.domain = domain;
  o.name = "bench-" + identity;
  if (!pki.empty()) {
    o.security_dir = pki;
    o.security_identity = identity;
  }
  return o;
}

// drone1: answers each event with a fleet state carrying the event's time.
int echo(int domain, const std::string& pki, double seconds) {
  auto p = cf::Participant::create(options(domain, pki, "drone1"));
  if (!p) return 1;
  const cf::ScaledClock clock(cf::wall_now_ns(), 1.0);
  cf::EventLoop loop(clock);
  cf::Writer<msg::DroneState> out(**p, cf::topics::fleet_state.on("drone1"));
  cf::Reader<msg::Event> in(**p, cf::topics::event, loop, [&](const msg::Event& e) {
    msg::DroneState s;
    s.drone_id("drone1");
    s.stamp(e.time());
    out.write(s);
  });
  loop.at(seconds, [&] { loop.stop(); });
  loop.run();
  return 0;
}

// The ground: N events, one at a time; the round-trip times in microseconds.
std::vector<double> ping(int domain, const std::string& pki, int rounds) {
  auto p = cf::Participant::create(options(domain, pki, "ground"));
  if (!p) return {};
  const cf::ScaledClock clock(cf::wall_now_ns(), 1.0);
  cf::EventLoop loop(clock);
  std::vector<double> rtt;
  double sent_at = -1;
  int seq = 0;
  cf::Writer<msg::Event> out(**p, cf::topics::event);
  auto send = [&] {
    msg::Event e;
    e.event_id("PING" + std::to_string(++seq));  // a new instance each time: keep-last-1 keeps every one
    sent_at = clock.now();
    e.time(sent_at);
    out.write(e);
  };
  cf::Reader<msg::DroneState> in(**p, cf::topics::fleet_state.on_any_vehicle(), loop, [&](const msg::DroneState& s) {
    if (s.stamp() != sent_at) return;
    rtt.push_back((clock.now() - sent_at) * 1e6);
    if (static_cast<int>(rtt.size()) < rounds)
      loop.post(send);
    else
      loop.stop();
  });
  bool started = false;
  loop.every(0.1, [&] {
    if (started || out.matched() == 0 || in.matched() == 0) return;
    started = true;
    loop.at(clock.now() + 1.0, send);  // matched; a second more for the keys to be exchanged
  });
  loop.at(60.0, [&] { loop.stop(); });
  loop.run();
  return rtt;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("cinefleet-security-bench: round-trip latency without and with DDS Security",
               "cinefleet-security-bench");
  std::string pki;
  int rounds = 500, domain = 201;
  bool echo_only = false;
  bool secure_echo = false;
  app.add_option("--pki", pki, "PKI folder with ground and drone1 (deploy/security/make-pki.sh)")->required();
  app.add_option("--rounds", rounds, "round trips per variant and batch")->default_val(500);
  app.add_option("--domain", domain, "DDS domain")->default_val(201);
  app.add_flag("--echo", echo_only, "(internal) be drone1's side");
  app.add_flag("--secure-echo", secure_echo, "(internal) with security");
  CLI11_PARSE(app, argc, argv);
  if (echo_only) return echo(domain, secure_echo ? pki : "", 70.0);
  std::cout << "variant  batch  p50_us  p90_us  p99_us  n\n";
  std::map<std::string, std::vector<double>> p50;
  for (int batch = 0; batch < 3; ++batch) {
    for (const std::string variant : {"plain", "secure"}) {
      const std::string dir = variant == "secure" ? pki : "";
      // A process of its own (exec, not a bare fork: the DDS library's threads do not survive a fork).
      const pid_t child = fork();
      if (child == 0) {
        const std::string d = std::to_string(domain);
        const char* secure_flag = dir.empty() ? nullptr : "--secure-echo";
        execl("/proc/self/exe", "cinefleet-security-bench", "--pki", pki.c_str(), "--domain", d.c_str(), "--echo",
              secure_flag, static_cast<char*>(nullptr));
        _exit(127);
      }
      const auto rtt = ping(domain, dir, rounds);
      kill(child, SIGTERM);
      waitpid(child, nullptr, 0);
      p50[variant].push_back(quantile(rtt, 0.5));
      std::cout << variant << "  " << batch << "  " << quantile(rtt, 0.5) << "  " << quantile(rtt, 0.9) << "  "
                << quantile(rtt, 0.99) << "  " << rtt.size() << std::endl;
    }
  }
  const double plain = quantile(p50["plain"], 0.5), secure = quantile(p50["secure"], 0.5);
  std::cout << "median p50: plain " << plain << " us, secure " << secure << " us, ratio " << secure / plain << "\n";
  return 0;
}
