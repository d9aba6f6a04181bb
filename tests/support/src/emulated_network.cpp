#include "cf/test/emulated_network.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

namespace cf::test {
namespace {

std::string netns_of(int pid) {
  return "/proc/" + std::to_string(pid) + "/ns/net";
}

bool own_namespace(int pid) {
  std::error_code ec;
  const auto theirs = std::filesystem::read_symlink(netns_of(pid), ec);
  return !ec && theirs != std::filesystem::read_symlink("/proc/self/ns/net", ec);
}

}  // namespace

EmulatedNetwork::EmulatedNetwork(std::vector<EmulatedHost> hosts, const std::vector<std::string>& link,
                                 const TempDir& dir)
    : hosts_(std::move(hosts)),
      control_(dir.file("link.ctl")),
      stats_(dir.file("link.json")),
      log_(dir.file("link.log")) {
  if (::geteuid() != 0) {
    why_not_ = "needs root (network namespaces, TUN)";
    return;
  }
  if (::access("/dev/net/tun", R_OK | W_OK) != 0) {
    why_not_ = "no /dev/net/tun";
    return;
  }
  for (const auto& h : hosts_) {
    const int pid = start_process({"/usr/bin/unshare", "--net", "sleep", "3600"}, dir.file("netns-" + h.name + ".log"));
    holders_.push_back(pid);
    if (!wait_until([&] { return own_namespace(pid); }, std::chrono::seconds(3))) {
      why_not_ =
          "cannot create network namespaces here (unshare --net): " + read_file(dir.file("netns-" + h.name + ".log"));
      return;
    }
  }
  std::vector<std::string> argv{bin("cinefleet-link-emulator")};
  for (std::size_t i = 0; i < hosts_.size(); ++i) {
    argv.insert(argv.end(), {"--host", hosts_[i].name + "=" + netns_of(holders_[i]) + "=" + hosts_[i].address});
  }
  argv.insert(argv.end(), link.begin(), link.end());
  argv.insert(argv.end(), {"--control", control_, "--stats", stats_});
  emulator_ = start_process(argv, log_);
  if (!wait_until([&] { return read_file(log_).find("link emulator up") != std::string::npos; },
                  std::chrono::seconds(5))) {
    why_not_ = "the link emulator did not come up: " + read_file(log_);
  }
}

EmulatedNetwork::~EmulatedNetwork() {
  stop();
  for (const int pid : holders_) stop_process(pid);
}

std::vector<std::string> EmulatedNetwork::in(const std::string& host, const std::vector<std::string>& argv) const {
  for (std::size_t i = 0; i < hosts_.size(); ++i) {
    if (hosts_[i].name != host) continue;
    std::vector<std::string> out{"/usr/bin/nsenter", "--net=" + netns_of(holders_[i])};
    out.insert(out.end(), argv.begin(), argv.end());
    return out;
  }
  return {"/bin/false"};
}

void EmulatedNetwork::control(const std::string& line) const {
  std::ofstream fifo(control_);
  fifo << line << "\n";
}

std::string EmulatedNetwork::stop() {
  if (emulator_ > 0) {
    stop_process(emulator_);
    emulator_ = -1;
  }
  return read_file(stats_);
}

int wait_process(int pid, std::chrono::seconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  stop_process(pid);
  return -1;
}

}  // namespace cf::test
