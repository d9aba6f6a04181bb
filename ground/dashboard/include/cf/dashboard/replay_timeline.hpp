#pragma once
// A recorded run as the page plays it: the same view the live page is pushed (FleetView), fed from the
// recording's samples in order, cut into deltas every `delta_period` of mission time (what changed) and
// whole keyframes every `keyframe_period`. The page seeks to t by taking the last keyframe before it and
// the deltas after, so a scrubber goes back as fast as forward, and draws it with the live page's code.
#include <nlohmann/json.hpp>

#include "cf/dashboard/fleet_view.hpp"

namespace cf::dashboard {

class ReplayTimeline {
 public:
  explicit ReplayTimeline(const Mission& mission, double delta_period = 0.2, double keyframe_period = 10.0);
  // The view to feed the next sample to; call at() with its mission time first.
  FleetView& view() { return view_; }
  // The recording's mission clock reached `t` (samples come in the order they were logged; their stamps
  // are not quite monotonic, the clock is): the periods it passed are cut.
  void at(double t);
  // {"mission", "start", "end", "map", "keyframes": [{"t", "sections"}], "deltas": [{"t", "sections"}]}
  [[nodiscard]] nlohmann::json document();

 private:
  void cut(double t);

  const Mission& mission_;
  FleetView view_;
  double delta_period_, keyframe_period_;
  bool started_ = false;
  double start_ = 0.0, clock_ = 0.0, next_delta_ = 0.0, next_keyframe_ = 0.0;
  std::uint64_t cut_revision_ = 0;
  nlohmann::json keyframes_ = nlohmann::json::array();
  nlohmann::json deltas_ = nlohmann::json::array();
};

}  // namespace cf::dashboard
