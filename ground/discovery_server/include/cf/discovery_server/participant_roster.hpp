#pragma once
// Who the discovery server serves: every participant that joined and has not left, by GUID, with the
// name it announced. What the ground's operator reads to see which hosts' processes are connected.
#include <map>
#include <string>
#include <vector>

namespace cf::discovery_server {

class ParticipantRoster {
 public:
  // Each returns the line to log, or empty when nothing changed (an announcement repeated).
  std::string joined(const std::string& guid, const std::string& name, double now);
  std::string left(const std::string& guid, const std::string& why, double now);

  [[nodiscard]] std::size_t size() const { return members_.size(); }
  // "N participants: name, name, ..." sorted by name.
  [[nodiscard]] std::string summary() const;

 private:
  struct Member {
    std::string name;
    double since = 0.0;
  };
  std::map<std::string, Member> members_;
};

}  // namespace cf::discovery_server
