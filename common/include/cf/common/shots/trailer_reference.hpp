#pragma once
// The trailer of Pereira et al. (2017), as the paper's Shot Executor uses it: a virtual trailer towed by
// the reference target (RT) on a bar of fixed length. The bar gives the RT frame's X axis: it turns
// smoothly when the RT turns (over about one bar length), freezes when the RT stops, and is unmoved by
// RT motion along itself, so noisy or waypoint-defined RT paths give a smooth frame without flips.
#include "cf/common/shots/shot_geometry.hpp"

namespace cf {

// The bar of a shot's trailer, part of the shot's geometry (the executor flies it, the report measures
// against it): at least 5 m, and at least half the shot's largest offset from its RT, so that RT noise
// turning the bar (about sigma / length rad) moves the drone at the end of its lever by at most ~2 sigma.
double trailer_length(const ShotSpec& shot);

class TrailerReference {
 public:
  explicit TrailerReference(double bar_length) : length_(bar_length) {}

  // Places the trailer behind the RT, the bar along the RT's current heading.
  void reset(const RtFrame& rt);
  // Tows the trailer by the RT's motion over dt; returns the RT frame with the bar's heading and rate.
  RtFrame update(const Vec3& rt_position, const Vec3& rt_velocity, double dt);

  [[nodiscard]] double heading() const { return heading_; }
  [[nodiscard]] const Vec2& trailer() const { return q_; }

 private:
  double length_;
  Vec2 q_ = Vec2::Zero();
  double heading_ = 0.0;
};

}  // namespace cf
