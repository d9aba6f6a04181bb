#pragma once
// The child processes of a run: started with their output in a log file, watched, and stopped cleanly
// (SIGTERM, then SIGKILL for any that do not exit in time).
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace cf::cli {

struct Child {
  std::string name;
  pid_t pid = -1;
  std::string log;
  bool running = false;
  int exit_code = -1;  // 128 + signal when killed by a signal
};

class ProcessGroup {
 public:
  ProcessGroup() = default;
  ~ProcessGroup();
  ProcessGroup(const ProcessGroup&) = delete;
  ProcessGroup& operator=(const ProcessGroup&) = delete;

  // argv[0] is the executable's path. Returns false when it cannot be started.
  bool spawn(const std::string& name, const std::vector<std::string>& argv, const std::string& log_file);
  // Reaps children that exited; returns the ones that exited since the last call.
  std::vector<Child> poll();
  // SIGTERM to every running child, wait up to `grace`, then SIGKILL. Returns the names killed by force.
  std::vector<std::string> stop_all(std::chrono::milliseconds grace);
  [[nodiscard]] const std::vector<Child>& children() const { return children_; }

 private:
  std::vector<Child> children_;
};

}  // namespace cf::cli
