#include "cf/test/background_mission.hpp"

namespace cf::test {

BackgroundMission::BackgroundMission(const std::string& mission, const std::vector<std::string>& extra,
                                     std::chrono::seconds timeout, Recorded recorded) {
  std::vector<std::string> argv{bin("cinefleet"), "run",       mission, "--domain", std::to_string(domain_), "--out",
                                dir_.file("out"), "--timeout", "150"};
  if (recorded == Recorded::No) argv.emplace_back("--no-record");
  argv.insert(argv.end(), extra.begin(), extra.end());
  runner_ = std::thread([this, argv, timeout] { result_ = run_process(argv, timeout); });
}

BackgroundMission::~BackgroundMission() {
  if (runner_.joinable()) runner_.join();
}

const ProcessResult& BackgroundMission::finish() {
  if (runner_.joinable()) runner_.join();
  return result_;
}

}  // namespace cf::test
