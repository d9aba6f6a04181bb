#include "cf/target_tracker/target_filter.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace cf::tracker {

void TargetFilter::predict(State& st, double t, double q) {
  const double dt = t - st.t;
  if (dt <= 0.0) return;
  Mat6 f = Mat6::Identity();
  f.block<3, 3>(0, 3) = dt * Mat3::Identity();
  Mat6 qm = Mat6::Zero();
  qm.block<3, 3>(0, 0) = q * dt * dt * dt / 3.0 * Mat3::Identity();
  qm.block<3, 3>(0, 3) = q * dt * dt / 2.0 * Mat3::Identity();
  qm.block<3, 3>(3, 0) = q * dt * dt / 2.0 * Mat3::Identity();
  qm.block<3, 3>(3, 3) = q * dt * Mat3::Identity();
  st.x = f * st.x;
  st.p = f * st.p * f.transpose() + qm;
  st.t = t;
}

bool TargetFilter::update(State& st, const Fix& fix) const {
  const double sigma = std::max(fix.sigma, s_.min_sigma);
  if (!st.initialised) {
    st.x.head<3>() = fix.position;
    st.x.tail<3>() = fix.velocity.value_or(Vec3::Zero());
    const double speed_sigma =
        fix.velocity ? std::max(fix.velocity_sigma, s_.min_velocity_sigma) : s_.initial_speed_sigma;
    st.p = Mat6::Zero();
    st.p.block<3, 3>(0, 0) = sigma * sigma * Mat3::Identity();
    st.p.block<3, 3>(3, 3) = speed_sigma * speed_sigma * Mat3::Identity();
    st.t = fix.stamp;
    st.initialised = true;
    st.last_fix = fix.stamp;
    return true;
  }
  predict(st, fix.stamp, s_.acceleration_noise);
  // Position and, where given, velocity: each 3-vector's innovation must pass the gate.
  const bool with_velocity = fix.velocity.has_value();
  const Eigen::Index rows = with_velocity ? 6 : 3;
  Eigen::VectorXd innovation(rows);
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(rows, rows);
  innovation.head<3>() = fix.position - st.x.head<3>();
  r.topLeftCorner<3, 3>() = sigma * sigma * Mat3::Identity();
  if (with_velocity) {
    const double vs = std::max(fix.velocity_sigma, s_.min_velocity_sigma);
    innovation.tail<3>() = *fix.velocity - st.x.tail<3>();
    r.bottomRightCorner<3, 3>() = vs * vs * Mat3::Identity();
  }
  const Eigen::MatrixXd s = st.p.topLeftCorner(rows, rows) + r;
  for (Eigen::Index block = 0; block < rows; block += 3) {
    const Vec3 nu = innovation.segment<3>(block);
    if (nu.dot(s.block<3, 3>(block, block).ldlt().solve(nu)) > s_.gate_chi2) {
      ++st.consecutive_rejections;
      return false;
    }
  }
  const Eigen::MatrixXd k = st.p.leftCols(rows) * s.inverse();
  st.x += k * innovation;
  Mat6 ikh = Mat6::Identity();
  ikh.leftCols(rows) -= k;
  st.p = ikh * st.p;
  st.p = 0.5 * (st.p + st.p.transpose());
  st.last_fix = fix.stamp;
  st.consecutive_rejections = 0;
  return true;
}

void TargetFilter::replay() {
  current_ = checkpoint_;
  for (auto& e : history_) {
    e.outlier = !update(current_, e.fix);
    if (current_.consecutive_rejections >= s_.restart_after_rejections) {
      // The target is really elsewhere: start again from this fix.
      current_ = State{};
      update(current_, e.fix);
      e.outlier = false;
    }
  }
}

FixOutcome TargetFilter::add(const Fix& fix) {
  for (const auto& e : history_) {
    if (e.fix.seq == fix.seq || (e.fix.stamp == fix.stamp && e.fix.position == fix.position))
      return FixOutcome::Duplicate;
  }
  if (checkpoint_.initialised && fix.stamp <= checkpoint_.t) return FixOutcome::TooOld;
  const auto pos = std::upper_bound(history_.begin(), history_.end(), fix.stamp,
                                    [](double t, const Entry& e) { return t < e.fix.stamp; });
  history_.insert(pos, Entry{fix, false});
  replay();
  // Move fixes older than the history window into the checkpoint.
  const double newest = history_.back().fix.stamp;
  while (history_.size() > 1 && history_.front().fix.stamp < newest - s_.history) {
    const Entry& e = history_.front();
    if (!update(checkpoint_, e.fix) && checkpoint_.consecutive_rejections >= s_.restart_after_rejections) {
      checkpoint_ = State{};
      update(checkpoint_, e.fix);
    }
    history_.pop_front();
  }
  const auto it = std::find_if(history_.begin(), history_.end(),
                               [&](const Entry& e) { return e.fix.seq == fix.seq && e.fix.stamp == fix.stamp; });
  if (it != history_.end() && it->outlier) {
    ++rejected_;
    return FixOutcome::Outlier;
  }
  return FixOutcome::Accepted;
}

std::optional<Estimate> TargetFilter::estimate_at(double t) const {
  if (!current_.initialised) return std::nullopt;
  State st = current_;
  predict(st, t, s_.acceleration_noise);
  Estimate e;
  e.stamp = std::max(t, st.t);
  e.position = st.x.head<3>();
  e.velocity = st.x.tail<3>();
  e.covariance = st.p;
  e.last_fix = current_.last_fix;
  e.stale = t - current_.last_fix > s_.stale_after;
  return e;
}

}  // namespace cf::tracker
