#include "event_detector_component.hpp"

#include "cf/components/convert.hpp"

namespace cf::event_detector {

Status EventDetectorComponent::configure() {
  ConfigReader r(ctx_.config);
  DetectorSettings s;
  s.max_interpolation_gap = r.get<double>("event_detector.max_interpolation_gap");
  if (auto st = r.status(); !st) return st;
  detector_ = std::make_unique<EventDetector>(mission_, s);
  spdlog::info("watching {} auto event(s)", detector_->watching());

  auto& p = ctx_.participant;
  event_request_out_ = std::make_unique<Writer<msg::EventRequest>>(p, topics::event_request);
  event_in_ = std::make_unique<Reader<msg::Event>>(p, topics::event, ctx_.loop, [this](const msg::Event& e) {
    if (e.mission_id() == mission_.id) detector_->on_raised(e.event_id());
  });
  target_estimate_in_ = std::make_unique<Reader<msg::TargetEstimate>>(
      p, topics::target_estimate.on_any_vehicle(), ctx_.loop,
      [this](const msg::TargetEstimate& e) {
        const TargetFix fix{e.target_id(), e.estimator_drone(), convert::from_msg(e.position()), e.stamp(), e.stale()};
        for (const auto& d : detector_->on_estimate(fix)) {
          spdlog::info("event {} detected at t={:.3f}: {}", d.event_id, d.time, d.reason);
          msg::EventRequest req;
          req.event_id(d.event_id);
          req.requester("event-detector");
          req.source(msg::EVENT_AUTO);
          req.time(d.time);
          req.stamp(ctx_.clock.now());
          event_request_out_->write(req);
        }
      },
      [](const msg::TargetEstimate& e) {
        const bool finite = std::isfinite(e.position().x()) && std::isfinite(e.position().y()) &&
                            std::isfinite(e.position().z()) && std::isfinite(e.stamp());
        return finite ? std::string() : "non-finite estimate of " + e.target_id();
      });
  for (const Status& st : {event_request_out_->status(), event_in_->status(), target_estimate_in_->status()}) {
    if (!st) return st;
  }
  return {};
}

}  // namespace cf::event_detector
