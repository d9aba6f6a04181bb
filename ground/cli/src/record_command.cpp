// `cinefleet record`: every topic of the table on the domain, as it arrives, into an MCAP recording
// (ground/recorder's logic); `cinefleet record --recover` and `cinefleet info`.
#include "record_command.hpp"

#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <optional>
#include <thread>

#include "cf/common/clock.hpp"
#include "cf/common/geodesy.hpp"
#include "cf/common/mcap/mcap_reader.hpp"
#include "cf/components/convert.hpp"
#include "cf/components/raw_endpoints.hpp"
#include "cf/recorder/recording.hpp"
#include "cf/recorder/recording_info.hpp"
#include "cinefleet/msg/idl_text.hpp"
#include "cli_participant.hpp"

namespace cf::cli {
namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT / SIGTERM: the recording is closed whole

void on_signal(int /*signal*/) {
  g_stop = true;
}

// User and system time of this process so far: what recording costs.
double process_cpu_seconds() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return s(u.ru_utime) + s(u.ru_stime);
}

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(wall_now_ns());
}

// The derived channels: drones from their fleet state, targets from the estimates (through the
// mission's origin, which the plan gives).
class Positions {
 public:
  std::optional<recorder::Position> from(const RawTopic& topic, const RawSample& s, std::uint64_t t) {
    if (topic.name == topics::plan.name) {
      msg::Plan plan;
      if (!frame_ && decode_raw(s.bytes, plan)) frame_.emplace(convert::from_msg(plan.origin()));
      return std::nullopt;
    }
    if (topic.name == topics::fleet_state.name) {
      msg::DroneState d;
      if (!decode_raw(s.bytes, d)) return std::nullopt;
      return recorder::Position{d.drone_id(),  false,         d.geo().lat(),
                                d.geo().lon(), d.geo().alt(), convert::from_msg(d.position()),
                                d.yaw(),       0.0,           t};
    }
    if (topic.name == topics::target_estimate.name && frame_) {
      msg::TargetEstimate e;
      if (!decode_raw(s.bytes, e)) return std::nullopt;
      const Vec3 p = convert::from_msg(e.position());
      const GeoPoint g = frame_->to_geo(p);
      const double sigma = std::sqrt(std::max(0.0, 0.5 * (e.covariance()[0][0] + e.covariance()[1][1])));
      return recorder::Position{e.target_id() + "@" + e.estimator_drone(), true, g.lat, g.lon, g.alt, p, 0.0, sigma, t};
    }
    return std::nullopt;
  }

 private:
  std::optional<LocalFrame> frame_;
};

// Samples each reader holds per instance until its listener takes them: a loaded host can hold the
// listener back for tens of milliseconds while a drone's truth comes at 50 Hz of mission time (200 Hz at
// 4x), and the profiles keep 1 to 16.
constexpr std::int32_t kKeptUntilTaken = 256;

// Samples as they arrive, handed from the middleware's threads to the loop that writes them: a chunk's
// compression or a slow disk must not hold a receive thread, whose socket would overflow meanwhile.
class Inbox {
 public:
  struct Arrived {
    const RawTopic* topic;
    RawSample sample;
    std::uint64_t received_ns;
  };
  void push(Arrived&& a) {
    const std::lock_guard lock(mutex_);
    arrived_.push_back(std::move(a));
  }
  std::vector<Arrived> take() {
    std::vector<Arrived> out;
    const std::lock_guard lock(mutex_);
    out.swap(arrived_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::vector<Arrived> arrived_;
};

}  // namespace

int record_command(const DdsOptions& o, const RecordOptions& r) {
  auto p = make_participant(o, "cinefleet-record");
  if (!p) {
    std::cerr << "cinefleet record: " << p.error().message << "\n";
    return 1;
  }
  auto writer = mcap::Writer::create(r.output);
  if (!writer) {
    std::cerr << "cinefleet record: " << writer.error().message << "\n";
    return 1;
  }
  recorder::Recording recording(std::move(*writer), std::string(msg::kIdlText));
  Positions positions;
  Inbox inbox;
  std::uint64_t failed = 0;
  const auto record_arrived = [&] {
    for (auto& a : inbox.take()) {
      const RawTopic& topic = *a.topic;
      const recorder::RecordedSample sample{
          topic.name,
          topic.type_name,
          a.sample.partition,
          a.sample.bytes,
          a.received_ns,
          a.sample.source_time > 0 ? static_cast<std::uint64_t>(a.sample.source_time) : a.received_ns,
          static_cast<std::uint32_t>(a.sample.writer_sequence)};
      if (!recording.record(sample)) ++failed;
      if (auto pos = positions.from(topic, a.sample, a.received_ns); pos && !recording.record_position(*pos)) ++failed;
    }
  };
  const std::vector<RawTopic> table = raw_topics();  // outlives the readers, which point into it
  std::vector<std::unique_ptr<RawReader>> readers;
  std::vector<std::string> vehicle_partitions;
  for (const auto& d : r.drones) vehicle_partitions.push_back(vehicle_partition(d));
  if (vehicle_partitions.empty()) vehicle_partitions = {std::string(kAnyVehiclePartition)};
  const bool link_only = r.link_only || (!o.security_dir.empty() && o.security_identity == "ground");
  for (const auto& topic : table) {
    if (link_only && topic.scope == TopicScope::Vehicle && !crosses_link(topic.name)) continue;
    if (!r.images && topic.name == topics::camera_image.name) continue;
    if (!r.autopilot_link &&
        (topic.name == topics::autopilot_command.name || topic.name == topics::autopilot_setpoint.name ||
         topic.name == topics::autopilot_state.name))
      continue;
    const auto partitions = topic.scope == TopicScope::Vehicle ? vehicle_partitions : std::vector<std::string>{};
    readers.push_back(std::make_unique<RawReader>(
        **p, topic, partitions,
        [&inbox, t = &topic](RawSample&& s) {
          inbox.push({t, std::move(s), now_ns()});
        },
        kKeptUntilTaken));
    if (auto st = readers.back()->status(); !st) {
      std::cerr << "cinefleet record: " << st.error().message << "\n";
      return 1;
    }
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::cerr << "cinefleet record: domain " << o.domain << ", " << readers.size() << " topics, into " << r.output
            << (r.drones.empty() ? " (every drone's partition)" : "") << (link_only ? ", what crosses the link" : "")
            << (r.images ? ", camera images included" : "")
            << (r.autopilot_link ? ", the simulated autopilot's link included" : "") << "\n";
  const auto start = std::chrono::steady_clock::now();
  auto next_flush = start;
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    record_arrived();
    const auto now = std::chrono::steady_clock::now();
    if (r.seconds > 0 && now - start >= std::chrono::duration<double>(r.seconds)) break;
    if (now >= next_flush) {
      next_flush = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(r.flush_period));
      if (auto st = recording.flush(); !st) std::cerr << "cinefleet record: " << st.error().message << "\n";
    }
  }
  readers.clear();  // no sample arrives while the file is closed
  record_arrived();
  const auto st = recording.close();
  std::uint64_t total = 0;
  for (const auto& [topic, n] : recording.counts()) total += n;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "cinefleet record: " << total << " messages on " << recording.counts().size() << " channels, "
            << recording.bytes_written() << " bytes in " << std::fixed << std::setprecision(1) << wall << " s, "
            << std::setprecision(2) << process_cpu_seconds() << " s of CPU ("
            << 100.0 * process_cpu_seconds() / std::max(wall, 1e-3) << " % of a core)"
            << (failed > 0 ? ", " + std::to_string(failed) + " not written" : "") << "\n";
  if (!st) {
    std::cerr << "cinefleet record: " << st.error().message << "\n";
    return 1;
  }
  return 0;
}

int recover_command(const std::string& from, const std::string& to) {
  const auto kept = mcap::recover(from, to);
  if (!kept) {
    std::cerr << "cinefleet record --recover: " << kept.error().message << "\n";
    return 1;
  }
  std::cout << to << ": " << kept->messages << " messages in " << kept->chunks << " chunks recovered from " << from
            << (kept->stopped.empty() ? "" : " (it stopped at: " + kept->stopped + ")") << "\n";
  return 0;
}

int info_command(const std::string& file) {
  const auto info = recorder::read_info(file);
  if (!info) {
    std::cerr << "cinefleet info: " << info.error().message << "\n";
    return 1;
  }
  std::cout << recorder::format_info(*info);
  return 0;
}

}  // namespace cf::cli
