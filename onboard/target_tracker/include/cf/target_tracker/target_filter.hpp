#pragma once
// Tracking of one actual target from its GPS fixes: a constant-velocity Kalman filter in local ENU. A fix
// may carry the receiver's Doppler velocity too (u-blox and the like measure it to about 0.1 m/s, ten
// times better than position differences do): it is fused with its own accuracy, and it is what gives a
// formation offset its heading.
// Fixes are processed in the order they were taken, not received: a late (out-of-order) fix is inserted
// into a short history and the filter is replayed from a checkpoint; a repeated fix is ignored; a fix
// whose innovation fails a chi-square gate is rejected (several in a row mean the target really moved:
// the filter restarts from the newest). Estimates are predicted to the time asked (latency compensation).
#include <Eigen/Core>
#include <deque>
#include <optional>

#include "cf/common/geometry.hpp"

namespace cf::tracker {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

struct FilterSettings {
  double acceleration_noise = 0.1;   // m^2/s^3: spectral density of the white-acceleration model
  double initial_speed_sigma = 5.0;  // m/s
  double gate_chi2 = 16.27;          // 3 dof, 99.9 %
  int restart_after_rejections = 5;
  double history = 2.0;              // s of fixes kept for out-of-order replay
  double stale_after = 2.0;          // s without an accepted fix
  double min_sigma = 0.05;           // m, floor on a fix's stated accuracy
  double min_velocity_sigma = 0.02;  // m/s, the same for its velocity
};

struct Fix {
  std::uint64_t seq = 0;
  double stamp = 0.0;  // when the fix was taken
  Vec3 position = Vec3::Zero();
  double sigma = 1.0;
  std::optional<Vec3> velocity = std::nullopt;  // Doppler velocity, ENU m/s, when the receiver gives one
  double velocity_sigma = 0.1;                  // its 1-sigma accuracy, m/s per axis
};

struct Estimate {
  double stamp = 0.0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Mat6 covariance = Mat6::Zero();
  double last_fix = 0.0;
  bool stale = false;
};

enum class FixOutcome { Accepted, Duplicate, TooOld, Outlier };

class TargetFilter {
 public:
  explicit TargetFilter(const FilterSettings& settings) : s_(settings) {}
  FixOutcome add(const Fix& fix);
  // The estimate predicted to time t; nothing before the first fix.
  [[nodiscard]] std::optional<Estimate> estimate_at(double t) const;
  [[nodiscard]] int rejected() const { return rejected_; }

 private:
  struct State {
    double t = 0.0;
    Vec6 x = Vec6::Zero();
    Mat6 p = Mat6::Identity();
    bool initialised = false;
    double last_fix = 0.0;
    int consecutive_rejections = 0;
  };
  struct Entry {
    Fix fix;
    bool outlier = false;
  };
  static void predict(State& st, double t, double q);
  // Applies one fix; returns false when the gate rejects it.
  bool update(State& st, const Fix& fix) const;
  void replay();

  FilterSettings s_;
  State checkpoint_;           // state before the oldest fix in history_
  State current_;              // state after the newest fix
  std::deque<Entry> history_;  // sorted by stamp
  int rejected_ = 0;
};

}  // namespace cf::tracker
