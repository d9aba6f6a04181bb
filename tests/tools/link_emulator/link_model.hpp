#pragma once
// The impairment of one direction of an emulated link (a test tool, not a component): each packet is
// lost with a probability, dropped while the link is out or its queue is full, serialised at the link's
// rate, and delivered after a one-way delay with jitter. Jitter is per packet, so packets can overtake
// each other, as on a radio link.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

namespace cf::linkemu {

struct Outage {
  double start = 0.0;  // s since the emulator started
  double end = 0.0;
};

struct LinkSettings {
  double delay = 0.0;                    // s one way
  double jitter = 0.0;                   // s, uniform +-
  double loss = 0.0;                     // 0..1
  double rate_bps = 0.0;                 // bit/s, 0: unlimited
  std::size_t queue_bytes = 256 * 1024;  // waiting for the rate beyond this: tail drop
};

struct LinkStats {
  std::uint64_t packets = 0, bytes = 0;  // offered
  std::uint64_t delivered = 0, delivered_bytes = 0;
  std::uint64_t lost = 0, lost_outage = 0, lost_queue = 0;
};

class Link {
 public:
  Link(const LinkSettings& s, std::uint64_t seed) : s_(s), rng_(seed) {}
  // When a packet of `bytes` offered at `now` arrives, or nothing when it is dropped.
  std::optional<double> offer(double now, std::size_t bytes, bool out);
  [[nodiscard]] const LinkStats& stats() const { return stats_; }

 private:
  LinkSettings s_;
  std::mt19937_64 rng_;
  double busy_until_ = 0.0;  // the rate's serialisation: when the last accepted packet has left
  LinkStats stats_;
};

bool in_outage(const std::vector<Outage>& outages, double t);

}  // namespace cf::linkemu
