// How often Fast DDS 2.9.1 aborts when participants stop together (ADR 0010): P processes, each one
// participant writing a drone's fleet state at 10 Hz and reading everyone's; half are stopped with
// SIGTERM at the same moment, the other half a lease later. Each deletes its endpoints and its participant
// and exits 0, unless Fast DDS aborts (SIGABRT: the assertion in PDP::check_remote_participant_liveliness,
// PDP.cpp:1140). The second half count the departures they heard (each a removal that races a lease
// timer) and the remotes they dropped at their lease's end. Variants, side by side in one run, round after
// round:
//   simple-4s     SIMPLE discovery, the loopback profile's lease (4 s): what every run had
//   simple-3600s  SIMPLE discovery, a lease of an hour
//   server        a discovery server (the bench), the P participants its clients
//   silent-4s     SIMPLE discovery, 4 s lease, each member leaving with its process as every cinefleet
//                 process does: endpoints deleted, the participant kept until exit_without_leaving, so
//                 no one hears a departure and each is dropped at its lease's end
// Usage (docs/benchmarks.md):  cinefleet-shutdown-bench [--participants 40] [--rounds 10] [--settle 6]
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <thread>
#include <vector>

#include "cf/components/endpoints.hpp"

namespace cf::embedded {
std::string_view loopback_qos_xml();
}

namespace {

namespace msg = cf::msg;

constexpr const char* kServerAddress = "127.0.0.1:";

struct Variant {
  std::string name;
  int lease_s = 4;
  bool server = false;
  bool silent = false;
};

// The loopback profile with its participants' lease set to `lease_s`, in a file of its own.
std::string profiles_with_lease(int lease_s) {
  const std::string xml(cf::embedded::loopback_qos_xml());
  const std::string path =
      "/tmp/cinefleet-shutdown-bench-" + std::to_string(::getpid()) + "-lease" + std::to_string(lease_s) + ".xml";
  std::ofstream(path) << std::regex_replace(xml, std::regex("<leaseDuration><sec>[0-9]+</sec>"),
                                            "<leaseDuration><sec>" + std::to_string(lease_s) + "</sec>");
  return path;
}

// Counts the departures a participant hears (a remote's dispose: the removal that races a lease timer) and
// the remotes it drops at their lease's end (the removal on the timer's own thread).
class DepartureCount final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status == Info::REMOVED_PARTICIPANT) ++heard;
    if (info.status == Info::DROPPED_PARTICIPANT) ++dropped;
  }
  std::atomic<int> heard{0}, dropped{0};
};

cf::Participant::Options options(int domain, const std::string& profiles, const std::string& name, int server_port,
                                 bool silent = false) {
  cf::Participant::Options o;
  o.leave_with_process = silent;
  o.domain = domain;
  o.name = name;
  o.profiles_file = profiles;
  if (server_port > 0) o.discovery_servers = {kServerAddress + std::to_string(server_port)};
  return o;
}

// One participant: writes drone K's state at 10 Hz, reads every drone's, until SIGTERM; then deletes its
// endpoints and its participant (or, silent, only its endpoints) and exits 0. Writes the departures it
// heard and the remotes it dropped to `tally`.
int member(int domain, const std::string& profiles, int k, int server_port, bool silent, const std::string& tally) {
  DepartureCount departures;
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  auto o = options(domain, profiles, "member" + std::to_string(k), server_port, silent);
  o.listener = &departures;
  auto p = cf::Participant::create(o);
  if (!p) {
    std::cerr << p.error().message << "\n";
    return 3;
  }
  const std::string drone = "drone" + std::to_string(k);
  const cf::ScaledClock clock(cf::wall_now_ns(), 1.0);
  {
    cf::EventLoop loop(clock);
    cf::Writer<msg::DroneState> out(**p, cf::topics::fleet_state.on(drone));
    std::atomic<int> heard{0};
    cf::Reader<msg::DroneState> in(**p, cf::topics::fleet_state.on_any_vehicle(), loop,
                                   [&](const msg::DroneState&) { ++heard; });
    loop.every(0.1, [&] {
      msg::DroneState s;
      s.drone_id(drone);
      s.stamp(clock.now());
      out.write(s);
    });
    std::thread t([&] { loop.run(); });
    int sig = 0;
    sigwait(&stop, &sig);
    loop.stop();
    t.join();
  }
  p->reset();
  std::ofstream(tally) << departures.heard << " " << departures.dropped << "\n";
  if (silent) cf::exit_without_leaving(0);
  return 0;
}

std::string tally_file(int domain, int k) {
  return "/tmp/cinefleet-shutdown-bench-" + std::to_string(domain) + "-" + std::to_string(k) + ".tally";
}

struct Tally {
  int runs = 0, aborted = 0, other = 0, heard = 0, dropped = 0;
};

// One round of a variant: the P members started, left `settle` seconds to discover one another; half
// stopped together, the others a lease later. Counts the members that died by a signal and what the
// second half heard of the first.
void round_of(const Variant& v, int participants, double settle, int domain, const std::string& self, Tally& t) {
  const std::string profiles = profiles_with_lease(v.lease_s);
  const int port = v.server ? 17800 + domain : 0;
  std::unique_ptr<cf::Participant> server;
  if (v.server) {
    auto o = options(domain, profiles, "server", port);
    o.discovery_server_id = 0;
    auto s = cf::Participant::create(o);
    if (!s) {
      std::cerr << "server: " << s.error().message << "\n";
      return;
    }
    server = std::move(*s);
  }
  std::vector<pid_t> pids;
  for (int k = 0; k < participants; ++k) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      const std::string d = std::to_string(domain), kk = std::to_string(k), pp = std::to_string(port);
      const std::string tally = tally_file(domain, k);
      std::vector<const char*> args{self.c_str(),     "--member", kk.c_str(), "--domain", d.c_str(),    "--profiles",
                                    profiles.c_str(), "--port",   pp.c_str(), "--tally",  tally.c_str()};
      if (v.silent) args.push_back("--silent");
      args.push_back(nullptr);
      ::execv(self.c_str(), const_cast<char* const*>(args.data()));
      ::_exit(127);
    }
    pids.push_back(pid);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(settle));
  // Half stop together, as at the end of a run; the other half hear them go (or drop them at their
  // lease's end) and stop a lease later.
  const auto half = pids.begin() + static_cast<std::ptrdiff_t>(pids.size() / 2);
  for (auto it = pids.begin(); it != half; ++it) ::kill(*it, SIGTERM);
  std::this_thread::sleep_for(std::chrono::seconds(v.lease_s < 60 ? v.lease_s + 2 : 2));
  for (auto it = half; it != pids.end(); ++it) ::kill(*it, SIGTERM);
  for (std::size_t i = 0; i < pids.size(); ++i) {
    int status = 0;
    ::waitpid(pids[i], &status, 0);
    ++t.runs;
    const int k = static_cast<int>(i);
    std::ifstream in(tally_file(domain, k));
    int heard = 0, dropped = 0;
    if (in >> heard >> dropped) t.heard += heard, t.dropped += dropped;
    std::remove(tally_file(domain, k).c_str());
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGABRT) {
      ++t.aborted;
    } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      ++t.other;
    }
  }
  server.reset();
  std::remove(profiles.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Fast DDS 2.9.1's abort when participants stop together, per discovery variant (ADR 0010)");
  int participants = 40, rounds = 10, member_k = -1, domain = 180, port = 0;
  double settle = 6.0;
  std::string profiles;
  app.add_option("--participants", participants, "participants (processes) per round")->default_val(40);
  app.add_option("--rounds", rounds, "rounds of each variant")->default_val(10);
  app.add_option("--settle", settle, "seconds between start and stop")->default_val(6.0);
  app.add_option("--domain", domain, "first DDS domain id (each round its own)")->default_val(180);
  app.add_option("--member", member_k, "internal: run one member")->group("");
  app.add_option("--profiles", profiles, "internal")->group("");
  app.add_option("--port", port, "internal")->group("");
  bool silent = false;
  app.add_flag("--silent", silent, "internal")->group("");
  std::string tally_path;
  app.add_option("--tally", tally_path, "internal")->group("");
  CLI11_PARSE(app, argc, argv);
  if (member_k >= 0) return member(domain, profiles, member_k, port, silent, tally_path);

  const std::vector<Variant> variants{
      {"simple-4s", 4, false}, {"simple-3600s", 3600, false}, {"server", 4, true}, {"silent-4s", 4, false, true}};
  std::map<std::string, Tally> tally;
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const int d = domain + static_cast<int>((static_cast<std::size_t>(r) * variants.size() + v) % 40);
      round_of(variants[v], participants, settle, d, "/proc/self/exe", tally[variants[v].name]);
      const auto& t = tally[variants[v].name];
      std::cerr << "round " << r + 1 << " " << variants[v].name << ": " << t.aborted << " aborted, " << t.other
                << " other, of " << t.runs << " exits so far\n";
    }
  }
  // heard: departures (disposes) the members heard, each a removal racing a lease timer; dropped: remotes
  // removed at their lease's end, on the timer's own thread.
  std::printf("%-14s %8s %8s %8s %8s %8s\n", "variant", "exits", "aborted", "other", "heard", "dropped");
  for (const auto& v : variants) {
    const auto& t = tally[v.name];
    std::printf("%-14s %8d %8d %8d %8d %8d\n", v.name.c_str(), t.runs, t.aborted, t.other, t.heard, t.dropped);
  }
  return 0;
}
