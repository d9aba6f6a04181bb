#include "cf/components/wire_guard.hpp"

namespace cf {

WireCounts& WireGuard::counts(const std::string& type_name) {
  std::lock_guard lock(mutex_);
  auto& c = by_type_[type_name];
  if (!c) c = std::make_unique<WireCounts>();
  return *c;
}

void WireGuard::remote_endpoint(const std::string& topic, const std::string& type, const char* kind) {
  const auto it = known_.find(topic);
  if (it != known_.end() && it->second == type) return;
  ++foreign_;
  const std::string key = topic + " (" + type + ")";
  std::uint64_t n = 0;
  {
    std::lock_guard lock(mutex_);
    n = ++foreign_by_topic_[key];
  }
  if (n == 1) {
    spdlog::warn("foreign {} on {}: {}; nothing of it is read", kind, key,
                 it == known_.end() ? "not a topic of cinefleet's table" : "the table's type there is " + it->second);
  }
}

std::uint64_t WireGuard::total(std::atomic<std::uint64_t> WireCounts::*counter) const {
  std::lock_guard lock(mutex_);
  std::uint64_t n = 0;
  for (const auto& [type, c] : by_type_) n += ((*c).*counter).load();
  return n;
}

std::string WireGuard::summary() const {
  std::lock_guard lock(mutex_);
  std::string out;
  for (const auto& [type, c] : by_type_) {
    const auto bad = c->undecodable.load();
    const auto big = c->oversized.load();
    if (bad + big == 0) continue;
    out += (out.empty() ? "" : ", ") + type + ": " + std::to_string(bad) + " undecodable, " + std::to_string(big) +
           " oversized";
  }
  for (const auto& [key, n] : foreign_by_topic_) {
    out += (out.empty() ? "" : ", ") + std::string("foreign endpoints on ") + key + ": " + std::to_string(n);
  }
  return out;
}

}  // namespace cf
