#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace cf::cli {

struct RunOptions {
  std::string mission;
  double speed = 1.0;
  std::string out_dir;         // default: out/<mission id>-<time>
  int domain = -1;             // -1: pick a free one
  double timeout = 900.0;      // mission seconds
  bool manual_events = false;  // do not raise manual events at their expected time
  std::string profiles_file;
  std::vector<std::string> settings;  // --set [DRONE:]KEY=VALUE, routed to the components that read KEY
  std::string bin_dir;                // where the component executables are
  std::string host = "all";           // all | ground | a drone id: the processes this host runs
  std::string host_file;              // deploy/hosts/*.yaml: settings of this host (before --set)
  std::int64_t epoch_ns = 0;          // mission time 0 (wall ns); 0: 1.5 s from now (one host only)
  std::string security_dir;           // --secure: the PKI folder (deploy/security/make-pki.sh)
  std::string layout;                 // processes | per-drone | single; empty: the host file's, or processes
  std::vector<std::string> apart;     // components kept in a process of their own (e.g. shot-executor)
  bool record = true;                 // the host that controls the mission records it: OUT/run.mcap
  int dashboard_port = -1;            // >= 0: the ground host serves the dashboard on it (0: a free port)
};

// Runs a mission in simulation, its components in the processes of a layout: the whole system on one machine, or
// one host's share of it (the same mission, domain and epoch on every host). The host that runs the
// mission controller writes the report.
int run_command(const RunOptions& o);

// A DDS domain id no other cinefleet run on this machine holds (kept while the process lives).
int reserve_domain(int first, int last);

}  // namespace cf::cli
