#include "cf/test/npm_peer.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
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
  const std::string wanted = joined(packages);
  // A marker per set of packages: the peers of several tests share the folder (npm adds to it).
  const std::string marker = dir + "/.installed-" + std::to_string(std::hash<std::string>{}(wanted));
  if (fs::exists(marker) && read_file(marker) == wanted) return {};
  // A failure is kept a few minutes, so that the other tests of this run skip at once with its reason
  // rather than each wait for npm's timeouts again.
  const std::string failed = dir + "/.install-failed";
  if (fs::exists(failed) && fs::file_time_type::clock::now() - fs::last_write_time(failed) < std::chrono::minutes(10)) {
    return read_file(failed);
  }
  std::vector<std::string> argv{
      "/usr/bin/env",         "npm", "install", "--prefix", dir, "--no-audit", "--no-fund", "--fetch-retries=1",
      "--fetch-timeout=30000"};
  argv.insert(argv.end(), packages.begin(), packages.end());
  const auto r = run_process(argv, std::chrono::seconds(240));
  if (r.exit_code != 0) {
    const std::string why =
        "npm install " + wanted + " failed (no network to npm, or a TLS proxy npm does not trust?): " + r.output;
    write_file(failed, why);
    return why;
  }
  fs::remove(failed);
  write_file(marker, wanted);
  return {};
}

}  // namespace cf::test
