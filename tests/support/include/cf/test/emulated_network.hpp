#pragma once
// Hosts on one machine: each a network namespace (held by an `unshare --net` process, so nothing is left
// mounted), linked by cinefleet-link-emulator through a TUN device in each. Needs root, util-linux and
// /dev/net/tun; where any is missing, why_not() says so and the test skips.
#include <string>
#include <vector>

#include "cf/test/support.hpp"

namespace cf::test {

struct EmulatedHost {
  std::string name;
  std::string address;  // IPv4 of its cf0 (the documentation range 192.0.2.0/24)
};

class EmulatedNetwork {
 public:
  // `link`: the emulator's impairment options (--delay 0.05 ...), the same for every direction.
  EmulatedNetwork(std::vector<EmulatedHost> hosts, const std::vector<std::string>& link, const TempDir& dir);
  ~EmulatedNetwork();
  EmulatedNetwork(const EmulatedNetwork&) = delete;
  EmulatedNetwork& operator=(const EmulatedNetwork&) = delete;

  // Empty when the network is up; else why it cannot run here.
  [[nodiscard]] const std::string& why_not() const { return why_not_; }
  // argv run inside `host`'s namespace.
  [[nodiscard]] std::vector<std::string> in(const std::string& host, const std::vector<std::string>& argv) const;
  // A line for the emulator's control FIFO: "down [HOST]" or "up [HOST]".
  void control(const std::string& line) const;
  // Stops the emulator; its per-host counters (JSON text).
  std::string stop();

 private:
  std::vector<EmulatedHost> hosts_;
  std::vector<int> holders_;  // pids of the namespace holders, by host
  int emulator_ = -1;
  std::string control_, stats_, log_;
  std::string why_not_;
};

// Waits up to `timeout` for a process started with start_process to exit; its exit code, or -1 (it was
// then killed).
int wait_process(int pid, std::chrono::seconds timeout);

}  // namespace cf::test
