#pragma once
// What a participant's writers wrote, per topic and partition: logged when a process stops, so that a
// recording's counts can be checked against the writers' own (docs/recording.md, "nothing lost").
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace cf {

class WrittenCounts {
 public:
  struct Counter {
    std::atomic<std::uint64_t> written{0};
    std::atomic<std::uint64_t> while_matched{0};  // with a reader matched: what a recorder could have had
  };
  // The counter of a writer of `topic` in `partitions`, stable for the object's life (writers of the
  // same topic and partitions share it).
  Counter& counter(const std::string& topic, const std::vector<std::string>& partitions);
  // "TOPIC@PARTITION=WRITTEN/WHILE_MATCHED ..." (the default partition as "TOPIC=..."), by topic; empty when
  // nothing was written.
  [[nodiscard]] std::string summary() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Counter>> by_key_;
};

}  // namespace cf
