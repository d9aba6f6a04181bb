#include "link_model.hpp"

#include <algorithm>

namespace cf::linkemu {

std::optional<double> Link::offer(double now, std::size_t bytes, bool out) {
  ++stats_.packets;
  stats_.bytes += bytes;
  if (out) {
    ++stats_.lost_outage;
    return std::nullopt;
  }
  if (s_.loss > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < s_.loss) {
    ++stats_.lost;
    return std::nullopt;
  }
  double depart = now;
  if (s_.rate_bps > 0.0) {
    const double start = std::max(now, busy_until_);
    const double queued_bytes = (start - now) * s_.rate_bps / 8.0;
    if (queued_bytes + static_cast<double>(bytes) > static_cast<double>(s_.queue_bytes)) {
      ++stats_.lost_queue;
      return std::nullopt;
    }
    depart = start + static_cast<double>(bytes) * 8.0 / s_.rate_bps;
    busy_until_ = depart;
  }
  const double jitter = s_.jitter > 0.0 ? std::uniform_real_distribution<double>(-s_.jitter, s_.jitter)(rng_) : 0.0;
  ++stats_.delivered;
  stats_.delivered_bytes += bytes;
  return depart + std::max(0.0, s_.delay + jitter);
}

bool in_outage(const std::vector<Outage>& outages, double t) {
  return std::any_of(outages.begin(), outages.end(), [t](const Outage& o) { return t >= o.start && t < o.end; });
}

}  // namespace cf::linkemu
