#pragma once
// The target tracker of one drone: GPS fixes in, one filtered estimate per target out (predicted to the
// publication time), keyed by target and by this drone.
#include <map>
#include <memory>

#include "cf/components/component.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/target_tracker/target_filter.hpp"

namespace cf::tracker {

class TargetTrackerComponent final : public Component {
 public:
  TargetTrackerComponent(ComponentContext& ctx, std::string drone_id) : ctx_(ctx), drone_id_(std::move(drone_id)) {}
  Status configure() override;
  Status activate() override;
  void deactivate() override {}

 private:
  void publish();

  ComponentContext& ctx_;
  std::string drone_id_;
  FilterSettings settings_;
  double publish_period_ = 0.05;
  std::map<std::string, TargetFilter> filters_;
  std::uint64_t duplicates_ = 0, too_old_ = 0;

  // Reads
  std::unique_ptr<Reader<msg::TargetMeasurement>> target_measurement_in_;
  // Writes
  std::unique_ptr<Writer<msg::TargetEstimate>> target_estimate_out_;
};

}  // namespace cf::tracker
