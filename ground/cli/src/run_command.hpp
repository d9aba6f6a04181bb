#pragma once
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
};

// Runs a whole mission in simulation, each component its own process; writes the report.
int run_command(const RunOptions& o);

// A DDS domain id no other cinefleet run on this machine holds (kept while the process lives).
int reserve_domain(int first, int last);

}  // namespace cf::cli
