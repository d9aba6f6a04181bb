#pragma once
// `cinefleet run` of a mission in a thread of the test, for tests that act on a run while it flies.
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "cf/test/support.hpp"

namespace cf::test {

class BackgroundMission {
 public:
  // `cinefleet run MISSION --domain D --out DIR/out --timeout 150 [--no-record] EXTRA...` on a fresh
  // domain. Unrecorded unless asked: a test of something else should not carry the recorder's load.
  enum class Recorded { No, Yes };
  explicit BackgroundMission(const std::string& mission, const std::vector<std::string>& extra = {},
                             std::chrono::seconds timeout = std::chrono::seconds(120),
                             Recorded recorded = Recorded::No);
  ~BackgroundMission();
  BackgroundMission(const BackgroundMission&) = delete;
  BackgroundMission& operator=(const BackgroundMission&) = delete;

  [[nodiscard]] int domain() const { return domain_; }
  [[nodiscard]] const TempDir& dir() const { return dir_; }
  // Waits for the run to end.
  const ProcessResult& finish();
  // A file of the run's output folder (after finish): "report.json", "logs/scheduler-drone1.log".
  [[nodiscard]] std::string out(const std::string& name) const { return read_file(dir_.file("out/" + name)); }

 private:
  TempDir dir_;
  int domain_ = unique_domain_id();
  ProcessResult result_;
  std::thread runner_;
};

}  // namespace cf::test
