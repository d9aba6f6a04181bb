#include "cf/components/written_counts.hpp"

namespace cf {

WrittenCounts::Counter& WrittenCounts::counter(const std::string& topic, const std::vector<std::string>& partitions) {
  std::string key = topic;
  if (!partitions.empty()) key += "@" + partitions.front();  // a writer's samples go to its first partition's readers
  const std::lock_guard lock(mutex_);
  auto& c = by_key_[key];
  if (!c) c = std::make_unique<Counter>();
  return *c;
}

std::string WrittenCounts::summary() const {
  const std::lock_guard lock(mutex_);
  std::string out;
  for (const auto& [key, c] : by_key_) {
    if (c->written == 0) continue;
    out += (out.empty() ? "" : " ") + key + "=" + std::to_string(c->written.load()) + "/" +
           std::to_string(c->while_matched.load());
  }
  return out;
}

}  // namespace cf
