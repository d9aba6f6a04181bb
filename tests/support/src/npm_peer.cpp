#include "cf/test/npm_peer.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cf/test/support.hpp"

namespace cf::test {
namespace {

// Holds an exclusive flock on a file until destroyed.
class ExclusiveLock {
 public:
  explicit ExclusiveLock(const std::string& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0666)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~ExclusiveLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  ExclusiveLock(const ExclusiveLock&) = delete;
  ExclusiveLock& operator=(const ExclusiveLock&) = delete;

 private:
  int fd_;
};

std::string joined(const std::vector<std::string>& packages) {
  std::ostringstream out;
  for (const auto& p : packages) out << p << "\n";
  return out.str();
}

}  // namespace

std::string install_npm_packages(const std::string& dir, const std::vector<std::string>& packages) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const ExclusiveLock lock(dir + "/.install.lock");
  const std::string marker = dir + "/.installed";
  const std::string wanted = joined(packages);
  if (fs::exists(marker) && read_file(marker) == wanted) return {};
  std::vector<std::string> argv{"/usr/bin/env", "npm", "install", "--prefix", dir, "--no-audit", "--no-fund"};
  argv.insert(argv.end(), packages.begin(), packages.end());
  const auto r = run_process(argv, std::chrono::seconds(240));
  if (r.exit_code != 0) return "npm install " + wanted + " failed (no network to npm?): " + r.output;
  write_file(marker, wanted);
  return {};
}

}  // namespace cf::test
