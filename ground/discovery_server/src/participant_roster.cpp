#include "cf/discovery_server/participant_roster.hpp"

#include <algorithm>

#include "cf/common/log.hpp"

namespace cf::discovery_server {

std::string ParticipantRoster::joined(const std::string& guid, const std::string& name, double now) {
  if (!members_.emplace(guid, Member{name, now}).second) return {};
  return fmt::format("{} joined ({}), {} served", name.empty() ? "(unnamed)" : name, guid, members_.size());
}

std::string ParticipantRoster::left(const std::string& guid, const std::string& why, double now) {
  const auto it = members_.find(guid);
  if (it == members_.end()) return {};
  std::string line = fmt::format("{} left ({}) after {:.1f} s, {} served", it->second.name, why,
                                       now - it->second.since, members_.size() - 1);
  members_.erase(it);
  return line;
}

std::string ParticipantRoster::summary() const {
  std::vector<std::string> names;
  for (const auto& [guid, m] : members_) names.push_back(m.name);
  std::sort(names.begin(), names.end());
  std::string out = std::to_string(names.size()) + " participants:";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : " ") + names[i];
  return out;
}

}  // namespace cf::discovery_server
