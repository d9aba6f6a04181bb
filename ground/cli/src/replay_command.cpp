// `cinefleet replay`: every recorded DDS sample published again, as the bytes it was recorded in, under
// its own topic, type and partition, spaced as it was logged divided by --speed. It refuses a domain on
// which another participant writes one of those topics: a past flight's plans and commands mixed with
// a live system's would be obeyed (--force when that is meant).
#include "replay_command.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "cf/common/mcap/mcap_reader.hpp"
#include "cf/components/raw_endpoints.hpp"
#include "cf/recorder/replay_selection.hpp"
#include "cli_participant.hpp"

namespace cf::cli {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::atomic<bool> g_stop{false};

void on_signal(int /*signal*/) {
  g_stop = true;
}

// Other participants' writers of the topics the replay publishes: a live system on the domain.
class LiveWriters final : public dds::DomainParticipantListener {
 public:
  explicit LiveWriters(std::set<std::string> topics) : topics_(std::move(topics)) {}
  void on_publisher_discovery(dds::DomainParticipant* p, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    const std::string topic = info.info.topicName().to_string();
    if (topics_.count(topic) == 0 || info.info.guid().guidPrefix == p->guid().guidPrefix) return;
    const std::lock_guard lock(mutex_);
    found_.insert(topic);
  }
  [[nodiscard]] std::set<std::string> found() const {
    const std::lock_guard lock(mutex_);
    return found_;
  }

 private:
  std::set<std::string> topics_;
  mutable std::mutex mutex_;
  std::set<std::string> found_;
};

// A copy: a message's view lives only as long as its decompressed chunk.
struct Queued {
  std::uint64_t log_time;
  std::uint16_t channel;
  SerializedBytes data;
};

}  // namespace

int replay_command(const DdsOptions& o, const ReplayOptions& r) {
  auto reader = mcap::Reader::open(r.file);
  if (!reader) {
    std::cerr << "cinefleet replay: " << reader.error().message << "\n";
    return 1;
  }
  std::vector<Queued> queue;
  const auto scan = reader->scan([&](const mcap::Schema*, const mcap::Channel& c, const mcap::MessageView& m) {
    if (c.message_encoding == "cdr") queue.push_back({m.log_time, c.id, {m.data.begin(), m.data.end()}});
  });
  if (!scan.stopped.empty())
    std::cerr << "cinefleet replay: " << r.file << " stops early (" << scan.stopped << "): replaying what it holds\n";
  const auto chosen = recorder::replay_channels(scan.channels, r.topics);
  std::map<std::string, RawTopic> table;
  for (auto& t : raw_topics()) table.emplace(t.name, std::move(t));
  std::set<std::string> names;
  for (const auto& c : chosen) names.insert(c.dds_topic);

  LiveWriters live(names);
  auto p = make_participant(o, "cinefleet-replay", &live);
  if (!p) {
    std::cerr << "cinefleet replay: " << p.error().message << "\n";
    return 1;
  }
  std::map<std::uint16_t, std::unique_ptr<RawWriter>> writers;
  for (const auto& c : chosen) {
    const auto t = table.find(c.dds_topic);
    if (t == table.end() || t->second.type_name != c.dds_type) {
      std::cerr << "cinefleet replay: " << c.channel << " skipped: " << c.dds_topic << " of type " << c.dds_type
                << " is not a topic of this version's table\n";
      continue;
    }
    auto w = std::make_unique<RawWriter>(**p, t->second,
                                         c.partition.empty() ? std::vector<std::string>{} : std::vector{c.partition});
    if (auto st = w->status(); !st) {
      std::cerr << "cinefleet replay: " << c.channel << ": " << st.error().message << "\n";
      return 1;
    }
    writers.emplace(c.channel_id, std::move(w));
  }
  std::erase_if(queue, [&](const Queued& q) { return writers.count(q.channel) == 0; });
  std::stable_sort(queue.begin(), queue.end(),
                   [](const Queued& a, const Queued& b) { return a.log_time < b.log_time; });
  if (queue.empty()) {
    std::cerr << "cinefleet replay: nothing to replay in " << r.file << (r.topics.empty() ? "" : " on those topics")
              << "\n";
    return 1;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::this_thread::sleep_for(std::chrono::duration<double>(r.lead));  // the domain's readers match
  if (const auto found = live.found(); !found.empty() && !r.force) {
    std::cerr << "cinefleet replay: domain " << o.domain << " has a live writer of " << *found.begin()
              << (found.size() > 1 ? " and " + std::to_string(found.size() - 1) + " more of the recorded topics" : "")
              << ": a replay there would mix a past flight with it (another domain, or --force)\n";
    return 1;
  }
  const double span = static_cast<double>(queue.back().log_time - queue.front().log_time) * 1e-9;
  std::cerr << "cinefleet replay: " << queue.size() << " samples on " << writers.size() << " channels, " << span
            << " s recorded, at " << r.speed << "x on domain " << o.domain << "\n";
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t sent = 0, failed = 0;
  for (const auto& q : queue) {
    if (g_stop) break;
    std::this_thread::sleep_until(
        start + std::chrono::nanoseconds(recorder::replay_offset_ns(q.log_time, queue.front().log_time, r.speed)));
    if (writers.at(q.channel)->write(q.data)) {
      ++sent;
    } else {
      ++failed;
    }
  }
  // Reliable samples still in flight reach their readers before the writers go.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "cinefleet replay: " << sent << " samples published in " << took << " s"
            << (failed > 0 ? ", " + std::to_string(failed) + " refused by the middleware" : "")
            << (g_stop ? " (interrupted)" : "") << "\n";
  return failed == 0 && !g_stop ? 0 : 1;
}

}  // namespace cf::cli
