#pragma once
// The event detector component: target estimates and raised events in, event requests out.
#include <memory>

#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/event_detector/event_detector.hpp"

namespace cf::event_detector {

class EventDetectorComponent final : public Component {
 public:
  EventDetectorComponent(ComponentContext& ctx, Mission mission) : ctx_(ctx), mission_(std::move(mission)) {}
  Status configure() override;
  Status activate() override { return {}; }
  void deactivate() override {}

 private:
  ComponentContext& ctx_;
  Mission mission_;
  std::unique_ptr<EventDetector> detector_;

  // Reads
  std::unique_ptr<Reader<msg::TargetEstimate>> target_estimate_in_;
  std::unique_ptr<Reader<msg::Event>> event_in_;  // what is already raised (by anyone, before a restart)
  // Writes
  std::unique_ptr<Writer<msg::EventRequest>> event_request_out_;
};

}  // namespace cf::event_detector
