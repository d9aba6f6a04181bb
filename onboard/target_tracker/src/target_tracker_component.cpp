#include "target_tracker_component.hpp"

#include "cf/components/convert.hpp"

namespace cf::tracker {
namespace {

std::string check(const msg::TargetMeasurement& m) {
  const auto& p = m.position();
  if (m.target_id().empty()) return "fix without target id";
  if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()) || !std::isfinite(m.stamp()) ||
      !std::isfinite(m.sigma()) || m.sigma() < 0) {
    return "non-finite fix for " + m.target_id();
  }
  const auto& v = m.velocity();
  if (m.has_velocity() && (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z()) ||
                           !std::isfinite(m.velocity_sigma()) || m.velocity_sigma() < 0)) {
    return "non-finite velocity in a fix for " + m.target_id();
  }
  return {};
}

}  // namespace

Status TargetTrackerComponent::configure() {
  ConfigReader r(ctx_.config);
  settings_.acceleration_noise = r.get<double>("target_tracker.acceleration_noise");
  settings_.initial_speed_sigma = r.get<double>("target_tracker.initial_speed_sigma");
  settings_.gate_chi2 = r.get<double>("target_tracker.gate_chi2");
  settings_.restart_after_rejections = r.get<int>("target_tracker.restart_after_rejections");
  settings_.history = r.get<double>("target_tracker.history");
  settings_.stale_after = r.get<double>("target_tracker.stale_after");
  publish_period_ = 1.0 / r.get<double>("target_tracker.publish_rate");
  if (auto st = r.status(); !st) return st;
  target_measurement_in_ = std::make_unique<Reader<msg::TargetMeasurement>>(
      ctx_.participant, topics::target_measurement, ctx_.loop,
      [this](const msg::TargetMeasurement& m) {
        auto it = filters_.try_emplace(m.target_id(), settings_).first;
        Fix fix{m.seq(), m.stamp(), convert::from_msg(m.position()), m.sigma()};
        if (m.has_velocity()) fix.velocity = convert::from_msg(m.velocity()), fix.velocity_sigma = m.velocity_sigma();
        const auto outcome = it->second.add(fix);
        if (outcome == FixOutcome::Duplicate) ++duplicates_;
        if (outcome == FixOutcome::TooOld) ++too_old_;
      },
      check);
  target_estimate_out_ =
      std::make_unique<Writer<msg::TargetEstimate>>(ctx_.participant, topics::target_estimate.on(drone_id_));
  if (auto st = target_measurement_in_->status(); !st) return st;
  return target_estimate_out_->status();
}

Status TargetTrackerComponent::activate() {
  ctx_.loop.every(publish_period_, [this] { publish(); });
  return {};
}

void TargetTrackerComponent::publish() {
  const double now = ctx_.clock.now();
  for (const auto& [id, filter] : filters_) {
    const auto e = filter.estimate_at(now);
    if (!e) continue;
    msg::TargetEstimate m;
    m.target_id(id);
    m.estimator_drone(drone_id_);
    m.stamp(e->stamp);
    m.position(convert::to_msg(e->position));
    m.velocity(convert::to_msg(e->velocity));
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j)
        m.covariance()[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = e->covariance(i, j);
    }
    m.stale(e->stale);
    m.last_fix(e->last_fix);
    target_estimate_out_->write(m);
  }
}

}  // namespace cf::tracker
