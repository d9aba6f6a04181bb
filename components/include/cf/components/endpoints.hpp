#pragma once
// Typed DDS endpoints. A Writer<Msg> publishes one topic of the table; a Reader<Msg> delivers every valid
// sample to a handler on the component's event loop. A sample that fails the reader's validator
// (malformed, non-finite, foreign) is dropped and counted, never handed to the logic. A stream whose
// handler may be slower than its rate (camera images) reads newest-only: a sample still waiting for
// the loop when a newer one arrives is skipped and counted, so the backlog (and the latency) stays one.
// A sample of a drone's topic (vehicle scope) that names another drone than the partition its writer
// writes in (a drone speaking for another) is dropped and counted as well.
#include <atomic>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "cf/common/log.hpp"
#include "cf/components/event_loop.hpp"
#include "cf/components/participant.hpp"

namespace cf {

template <typename Msg, typename = void>
struct HasDroneId : std::false_type {};
template <typename Msg>
struct HasDroneId<Msg, std::void_t<decltype(std::declval<const Msg&>().drone_id())>> : std::true_type {};

// The drone a sample speaks for (empty for types that name none).
template <typename Msg>
std::string sample_drone(const Msg& m) {
  if constexpr (std::is_same_v<Msg, msg::Alarm>) {
    return m.source();
  } else if constexpr (std::is_same_v<Msg, msg::TargetEstimate>) {
    return m.estimator_drone();
  } else if constexpr (HasDroneId<Msg>::value) {
    return m.drone_id();
  } else {
    return {};
  }
}

template <typename Msg>
class Writer final : public eprosima::fastdds::dds::DataWriterListener {
 public:
  Writer(Participant& participant, const TopicBinding<Msg>& binding)
      : participant_(participant), name_(binding.spec.name) {
    error_ = binding.misuse();
    auto topic = participant.topic(binding.spec);
    if (!error_.empty() || !topic) {
      if (error_.empty()) error_ = topic.error().message;
      return;
    }
    counter_ = &participant.written().counter(name_, binding.partitions);
    publisher_ = participant.publisher(binding.partitions);
    if (publisher_ != nullptr) {
      writer_ = publisher_->create_datawriter_with_profile(*topic, std::string(binding.spec.qos_profile), this);
    }
    if (writer_ == nullptr)
      error_ = "cannot create writer for " + name_ + " with QoS profile " + std::string(binding.spec.qos_profile) +
               (participant.secure() ? " (or this identity's DDS Security permissions do not allow it)" : "");
  }
  ~Writer() override {
    if (writer_ != nullptr) publisher_->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  [[nodiscard]] Status status() const { return error_.empty() ? Status{} : Status(make_error(error_)); }
  bool write(const Msg& sample) {
    if (writer_ == nullptr) return false;
    Msg copy = sample;  // Fast DDS 2.9 takes a non-const pointer
    const bool ok = writer_->write(&copy);
    if (ok) {
      ++written_;
      ++counter_->written;
      if (matched_ > 0) ++counter_->while_matched;
    } else if (++failed_ <= 5 || failed_ % 100 == 0) {
      spdlog::warn("write #{} on {} failed", failed_, name_);
    }
    return ok;
  }
  [[nodiscard]] int matched() const { return matched_.load(); }
  // Every reader matched now has acknowledged every sample written (reliable profiles), waiting up to
  // `seconds` for it.
  [[nodiscard]] bool acknowledged(double seconds = 0.0) const {
    if (writer_ == nullptr) return false;
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(seconds)) == ReturnCode_t::RETCODE_OK;
  }
  [[nodiscard]] std::uint64_t written() const { return written_; }
  [[nodiscard]] const std::string& topic_name() const { return name_; }

  // The readers matched now (a GUID's prefix names the reader's participant).
  [[nodiscard]] std::vector<eprosima::fastrtps::rtps::GUID_t> matched_readers() const {
    const std::lock_guard<std::mutex> lock(readers_mutex_);
    return {readers_.begin(), readers_.end()};
  }

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& info) override {
    matched_ = info.current_count;
    const auto reader = eprosima::fastrtps::rtps::iHandle2GUID(info.last_subscription_handle);
    const std::lock_guard<std::mutex> lock(readers_mutex_);
    if (info.current_count_change > 0) readers_.insert(reader);
    if (info.current_count_change < 0) readers_.erase(reader);
  }

 private:
  Participant& participant_;
  std::string name_;
  std::string error_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::atomic<int> matched_{0};
  mutable std::mutex readers_mutex_;
  std::set<eprosima::fastrtps::rtps::GUID_t> readers_;
  std::uint64_t written_ = 0;
  std::uint64_t failed_ = 0;
  WrittenCounts::Counter* counter_ = nullptr;
};

template <typename Msg>
struct ReaderOptions {
  // Returns an empty string for a valid sample, else why it is dropped (counted, logged).
  std::function<std::string(const Msg&)> validator;
  // False for a valid sample meant for someone else (another drone's): ignored quietly, on the DDS
  // thread, before it can take the place of one of ours.
  std::function<bool(const Msg&)> wanted;
  bool newest_only = false;
  // > 0: a sample is handled within this many mission seconds, when the loop's thread wakes anyway
  // (EventLoop::post_within), for a component that only reads it at its own ticks. 0: at once.
  double within = 0.0;
};

template <typename Msg>
class Reader final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Handler = std::function<void(const Msg&)>;
  using Validator = std::function<std::string(const Msg&)>;

  Reader(Participant& participant, const TopicBinding<Msg>& binding, EventLoop& loop, Handler handler,
         Validator validator = {})
      : Reader(participant, binding, loop, std::move(handler), ReaderOptions<Msg>{std::move(validator), {}, false}) {}
  Reader(Participant& participant, const TopicBinding<Msg>& binding, EventLoop& loop, Handler handler,
         ReaderOptions<Msg> options)
      : participant_(participant),
        loop_(loop),
        handler_(std::move(handler)),
        validator_(std::move(options.validator)),
        wanted_(std::move(options.wanted)),
        newest_only_(options.newest_only),
        within_(options.within),
        drones_topic_(binding.spec.scope == TopicScope::Vehicle),
        name_(binding.spec.name) {
    error_ = binding.misuse();
    auto topic = participant.topic(binding.spec);
    if (!error_.empty() || !topic) {
      if (error_.empty()) error_ = topic.error().message;
      return;
    }
    subscriber_ = participant.subscriber(binding.partitions);
    if (subscriber_ != nullptr) {
      reader_ = subscriber_->create_datareader_with_profile(*topic, std::string(binding.spec.qos_profile), this);
    }
    if (reader_ == nullptr)
      error_ = "cannot create reader for " + name_ + " with QoS profile " + std::string(binding.spec.qos_profile) +
               (participant.secure() ? " (or this identity's DDS Security permissions do not allow it)" : "");
  }
  ~Reader() override {
    if (reader_ != nullptr) {
      reader_->set_listener(nullptr);
      subscriber_->delete_datareader(reader_);
    }
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  [[nodiscard]] Status status() const { return error_.empty() ? Status{} : Status(make_error(error_)); }
  [[nodiscard]] std::uint64_t received() const { return received_.load(); }
  [[nodiscard]] std::uint64_t dropped() const { return dropped_.load(); }
  // Newest-only readers: samples a newer one overtook before the loop handled them.
  [[nodiscard]] std::uint64_t skipped() const { return skipped_.load(); }
  [[nodiscard]] int matched() const { return matched_.load(); }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    const ScopedLogRoute route(loop_.log_route());  // a drop is logged as its component's
    Msg sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++received_;
      std::string why = drones_topic_ ? impostor(sample, info) : std::string();
      if (why.empty() && validator_) why = validator_(sample);
      if (!why.empty()) {
        const auto n = ++dropped_;
        if (n <= 5 || n % 100 == 0) spdlog::warn("dropped sample #{} on {}: {}", n, name_, why);
        continue;
      }
      if (wanted_ && !wanted_(sample)) continue;
      if (newest_only_) {
        keep_newest(std::move(sample));
      } else {
        deliver([this, s = std::move(sample)] { handler_(s); });
      }
      sample = Msg();
    }
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& info) override {
    matched_ = info.current_count;
  }

 private:
  void deliver(EventLoop::Task task) {
    if (within_ > 0.0) {
      loop_.post_within(within_, std::move(task));
    } else {
      loop_.post(std::move(task));
    }
  }
  void keep_newest(Msg sample) {
    const std::lock_guard<std::mutex> lock(pending_mutex_);
    if (pending_) ++skipped_;
    pending_ = std::move(sample);
    if (posted_) return;
    posted_ = true;
    deliver([this] {
      std::optional<Msg> s;
      {
        const std::lock_guard<std::mutex> l(pending_mutex_);
        s.swap(pending_);
        posted_ = false;
      }
      if (s) handler_(*s);
    });
  }

  // Why the sample is not its writer's drone's to send, or empty.
  std::string impostor(const Msg& sample, const eprosima::fastdds::dds::SampleInfo& info) const {
    if (participant_.is_own(info.publication_handle)) return {};  // this process's own writer
    const std::string drone = sample_drone(sample);
    const auto partitions = participant_.writer_partitions(info.publication_handle);
    if (partitions == nullptr) return "sample of '" + drone + "' from a writer never discovered";
    const std::string own = vehicle_partition(drone);
    for (const auto& p : *partitions) {
      if (p == own) return {};
    }
    std::string from;
    for (const auto& p : *partitions) from += (from.empty() ? "" : ", ") + p;
    return "sample of '" + drone + "' from a writer in partition(s) '" + from + "': another drone's";
  }

  Participant& participant_;
  EventLoop& loop_;
  Handler handler_;
  Validator validator_;
  std::function<bool(const Msg&)> wanted_;
  bool newest_only_;
  double within_;
  bool drones_topic_;  // vehicle scope: each drone writes its own samples only
  std::string name_;
  std::string error_;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> skipped_{0};
  std::mutex pending_mutex_;
  std::optional<Msg> pending_;  // newest-only: the sample waiting for the loop
  bool posted_ = false;
  std::atomic<int> matched_{0};
};

}  // namespace cf
