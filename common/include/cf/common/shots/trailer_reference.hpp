#pragma once
// The trailer of Pereira et al. (2017), as the paper's Shot Executor uses it: a virtual trailer towed by
// the reference target (RT) on a bar of fixed length. The bar gives the RT frame's X axis: it turns
// smoothly when the RT turns (over about one bar length), freezes when the RT stops, and is unmoved by
// RT motion along itself, so noisy or waypoint-defined RT paths give a smooth frame without flips. Only
// the RT's velocity turns it (the bar's kinematics): noise in the RT's position leaves it still.
#include <optional>

#include "cf/common/shots/shot_geometry.hpp"

namespace cf {

class TrailerReference {
 public:
  explicit TrailerReference(double bar_length) : length_(bar_length) {}

  // Places the trailer behind the RT, the bar along the RT's current heading.
  void reset(const RtFrame& rt);
  // Tows the trailer by the RT's motion over dt; returns the RT frame with the bar's heading and rate.
  RtFrame update(const Vec3& rt_position, const Vec3& rt_velocity, double dt);
  // The same for an RT frame: the frame back with the bar's heading and rate (its place on a rail kept).
  RtFrame update(const RtFrame& rt, double dt);

  [[nodiscard]] double heading() const { return heading_; }
  [[nodiscard]] const Vec2& trailer() const { return q_; }

 private:
  double length_;
  Vec2 q_ = Vec2::Zero();
  double heading_ = 0.0;
};

// The RT frames of a shot known in advance (a rail, or a target's expected route) as the executor flies
// them: the RT towing the shot's trailer from tau `from` on (the bar placed along `heading`, or along
// the RT's own), in steps of at most 0.05 s. Calls go forward in tau; an earlier one starts again.
class TowedTrajectory {
 public:
  TowedTrajectory(VirtualTrajectory rt, double bar_length, double from, std::optional<double> heading = {});
  RtFrame at(double tau);

 private:
  void restart();
  VirtualTrajectory rt_;
  TrailerReference trailer_;
  double from_;
  std::optional<double> heading_;
  double tau_ = 0.0;
  RtFrame frame_;
};

}  // namespace cf
