#include "cf/ual/radio_impairment.hpp"

#include <algorithm>
#include <functional>

namespace cf::ual {

RadioImpairment::RadioImpairment(const RadioImpairmentSettings& s, const std::string& seed)
    : s_(s), rng_(std::hash<std::string>{}(seed)) {}

std::optional<double> RadioImpairment::pass() {
  if (s_.loss > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < s_.loss) {
    ++lost_;
    return std::nullopt;
  }
  ++passed_;
  const double jitter = s_.jitter > 0.0 ? std::uniform_real_distribution<double>(-s_.jitter, s_.jitter)(rng_) : 0.0;
  return std::max(0.0, s_.delay + jitter);
}

}  // namespace cf::ual
