#include "process_group.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <thread>

namespace cf::cli {

ProcessGroup::~ProcessGroup() {
  stop_all(std::chrono::milliseconds(3000));
}

bool ProcessGroup::spawn(const std::string& name, const std::vector<std::string>& argv, const std::string& log_file) {
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    // A run killed outright (SIGKILL, a crashed test) must not leave its components flying on, unseen.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() == 1) ::_exit(1);  // the parent was gone before the line above
    const int fd = ::open(log_file.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    // The children must not inherit the CLI's blocked or ignored signals.
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execv(args[0], args.data());
    std::_Exit(127);
  }
  children_.push_back({name, pid, log_file, true, -1});
  return true;
}

std::vector<Child> ProcessGroup::poll() {
  std::vector<Child> exited;
  for (auto& c : children_) {
    if (!c.running) continue;
    int status = 0;
    if (::waitpid(c.pid, &status, WNOHANG) == c.pid) {
      c.running = false;
      c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      exited.push_back(c);
    }
  }
  return exited;
}

std::vector<std::string> ProcessGroup::stop_all(std::chrono::milliseconds grace) {
  for (auto& c : children_) {
    if (c.running) ::kill(c.pid, SIGTERM);
  }
  const auto deadline = std::chrono::steady_clock::now() + grace;
  auto any_running = [&] {
    poll();
    for (const auto& c : children_) {
      if (c.running) return true;
    }
    return false;
  };
  while (any_running() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::vector<std::string> killed;
  for (auto& c : children_) {
    if (!c.running) continue;
    ::kill(c.pid, SIGKILL);
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    c.running = false;
    c.exit_code = 128 + SIGKILL;
    killed.push_back(c.name);
  }
  return killed;
}

}  // namespace cf::cli
