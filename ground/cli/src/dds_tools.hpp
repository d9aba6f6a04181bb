#pragma once
// The CLI's DDS side: inspecting a running mission's domain and talking to it.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/result.hpp"

namespace cf::cli {

struct DdsOptions {
  int domain = 0;
  std::string profiles_file;                     // empty: built-in loopback profiles
  std::vector<std::string> initial_peers{};      // unicast discovery (a network without multicast)
  std::vector<std::string> discovery_servers{};  // or through discovery servers
  std::string security_dir{};                    // DDS Security PKI folder (empty: none)
  std::string security_identity = "ground";      // whose certificate in it
};

// Takes a host file's DDS settings (deploy/hosts/*.yaml: dds.profiles_file, dds.initial_peers), so a
// tool on that host finds the others as its components do.
Status apply_host_file(const std::string& file, DdsOptions& o);

int topics_command(const DdsOptions& o, double seconds);
// An on-board topic is read on board `drone` (empty: on board every drone).
int echo_command(const DdsOptions& o, const std::string& topic, const std::string& drone, int count, double seconds);
// The same from a recording: the samples of `topic` (on board `drone` when given) as they were recorded.
int echo_recorded(const std::string& file, const std::string& topic, const std::string& drone, int count);
int event_command(const DdsOptions& o, const std::string& event_id, double timeout);
// Sends the ground's alarm to `drone` (empty: all) and waits until its scheduler (every one) reports the
// emergency; `trace`: a timeline of discovery and statuses on stderr.
int alarm_command(const DdsOptions& o, const std::string& drone, const std::string& message, double timeout,
                  bool trace);
int status_command(const DdsOptions& o, double seconds);

// Follows a run's mission status (used by `run`).
class MissionWatch {
 public:
  static std::unique_ptr<MissionWatch> create(const DdsOptions& o, std::string& error);
  virtual ~MissionWatch() = default;
  // Latest mission state name ("running", "completed", "failed", ...) and message, if any was received.
  virtual std::optional<std::pair<std::string, std::string>> latest() = 0;
};

}  // namespace cf::cli
