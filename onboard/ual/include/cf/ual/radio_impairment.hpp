#pragma once
// A bad radio for the fleet telemetry this drone sends, in simulation: each sample is lost with a
// probability, and the rest arrive a fixed delay (plus jitter) late. The same seed gives the same
// losses, so a test run can be repeated. Real hardware sets loss and delay to 0 (the real link does it).
#include <cstdint>
#include <optional>
#include <random>
#include <string>

namespace cf::ual {

struct RadioImpairmentSettings {
  double loss = 0.0;    // 0..1
  double delay = 0.0;   // s of mission time
  double jitter = 0.0;  // s, uniform +-
};

class RadioImpairment {
 public:
  RadioImpairment(const RadioImpairmentSettings& s, const std::string& seed);
  // The delay this sample gets, or nothing when it is lost.
  std::optional<double> pass();
  [[nodiscard]] bool active() const { return s_.loss > 0.0 || s_.delay > 0.0 || s_.jitter > 0.0; }
  [[nodiscard]] std::uint64_t lost() const { return lost_; }
  [[nodiscard]] std::uint64_t passed() const { return passed_; }

 private:
  RadioImpairmentSettings s_;
  std::mt19937_64 rng_;
  std::uint64_t lost_ = 0, passed_ = 0;
};

}  // namespace cf::ual
