#pragma once
// Bad wire input, dropped and counted before any handler sees it: samples that do not decode (Fast
// DDS drops a sample whose deserialize returns false, silently; an exception other than fastcdr's
// NotEnoughMemory would escape the generated code into the middleware's thread), samples larger than
// their type can be, and remote endpoints on topics that are not in the topic table (or on a table
// topic with another type, which DDS never matches).
#include <fastdds/rtps/common/SerializedPayload.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "cf/common/log.hpp"

namespace cf {

struct WireCounts {
  std::atomic<std::uint64_t> undecodable{0};
  std::atomic<std::uint64_t> oversized{0};
};

// What one participant dropped, by type, and the foreign endpoints it saw. Thread-safe.
class WireGuard {
 public:
  // Topic name -> type name of the table: what this participant's endpoints may match.
  explicit WireGuard(std::map<std::string, std::string> known_topics) : known_(std::move(known_topics)) {}

  // The counters of a type, stable for the guard's life.
  WireCounts& counts(const std::string& type_name);
  // A remote writer or reader announced by discovery: counted (and logged once per topic and type) when
  // its topic is not in the table or has another type there.
  void remote_endpoint(const std::string& topic, const std::string& type, const char* kind);

  [[nodiscard]] std::uint64_t undecodable() const { return total(&WireCounts::undecodable); }
  [[nodiscard]] std::uint64_t oversized() const { return total(&WireCounts::oversized); }
  [[nodiscard]] std::uint64_t foreign_endpoints() const { return foreign_.load(); }
  // One line for the log at shutdown, empty when nothing was dropped.
  [[nodiscard]] std::string summary() const;

 private:
  // One counter summed over the types.
  [[nodiscard]] std::uint64_t total(std::atomic<std::uint64_t> WireCounts::*counter) const;

  const std::map<std::string, std::string> known_;
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<WireCounts>> by_type_;
  std::map<std::string, std::uint64_t> foreign_by_topic_;  // "topic (type)" -> endpoints
  std::atomic<std::uint64_t> foreign_{0};
};

// The generated PubSubType of a table type, with its samples' bytes bounded and every failure to
// decode a counted drop instead of a crash.
template <typename PubSub>
class GuardedPubSubType final : public PubSub {
 public:
  GuardedPubSubType(WireGuard& guard, std::size_t max_bytes)
      : counts_(guard.counts(PubSub::getName())), max_bytes_(max_bytes) {}

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    if (payload->length > max_bytes_) {
      note(counts_.oversized,
           "larger than its type's " + std::to_string(max_bytes_) + " bytes (" + std::to_string(payload->length) + ")");
      return false;
    }
    try {
      if (PubSub::deserialize(payload, data)) return true;
      note(counts_.undecodable, "does not decode (" + std::to_string(payload->length) + " bytes)");
    } catch (const std::exception& e) {
      note(counts_.undecodable, std::string("does not decode: ") + e.what());
    }
    return false;
  }

 private:
  void note(std::atomic<std::uint64_t>& counter, const std::string& why) const {
    const auto n = ++counter;
    if (n <= 5 || n % 100 == 0) spdlog::warn("dropped wire sample #{} of {}: {}", n, PubSub::getName(), why);
  }

  WireCounts& counts_;
  const std::size_t max_bytes_;
};

}  // namespace cf
