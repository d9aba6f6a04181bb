#include "cf/dashboard/replay_timeline.hpp"

#include <cmath>

namespace cf::dashboard {

ReplayTimeline::ReplayTimeline(const Mission& mission, double delta_period, double keyframe_period)
    : mission_(mission), view_(mission), delta_period_(delta_period), keyframe_period_(keyframe_period) {}

void ReplayTimeline::at(double t) {
  if (!std::isfinite(t)) return;
  if (!started_) {
    started_ = true;
    start_ = clock_ = t;
    next_delta_ = t + delta_period_;
    next_keyframe_ = t;  // the first keyframe holds the view before anything happened: the map only
    cut(t);
    return;
  }
  if (t <= clock_) return;
  // What was fed before this sample belongs to the period it fell in: cut every boundary passed.
  while (t >= next_delta_) {
    cut(next_delta_);
    next_delta_ += delta_period_;
  }
  clock_ = t;
}

void ReplayTimeline::cut(double t) {
  if (view_.revision() > cut_revision_) {
    auto changes = view_.changes_since(cut_revision_);
    deltas_.push_back({{"t", t}, {"sections", std::move(changes["sections"])}});
    cut_revision_ = view_.revision();
  }
  if (t >= next_keyframe_) {
    auto all = view_.changes_since(0);
    all["sections"].erase("map");  // once, at the top
    keyframes_.push_back({{"t", t}, {"sections", std::move(all["sections"])}});
    next_keyframe_ = t + keyframe_period_;
  }
}

nlohmann::json ReplayTimeline::document() {
  if (started_) cut(next_delta_);
  return {{"mission", mission_.id},       {"start", start_},         {"end", started_ ? next_delta_ : 0.0},
          {"map", mission_map(mission_)}, {"keyframes", keyframes_}, {"deltas", deltas_}};
}

}  // namespace cf::dashboard
