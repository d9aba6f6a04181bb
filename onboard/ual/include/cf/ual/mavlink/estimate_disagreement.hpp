#pragma once
// How far an autopilot's velocity estimate is from the change of its own position estimate. An EKF moves
// its position by its velocity and pulls it towards the GPS fixes besides; while its velocity is off, the
// position moves less (or more) than the velocity says. The autopilot's position loop is proportional
// (velocity target = the setpoint's velocity + gain x position error) and its velocity loop reaches the
// *estimated* velocity, so at a hover the estimate stays off its setpoint by disagreement / gain: PX4 on
// SIH disagrees with itself by 0.2-0.6 m/s for seconds at a time and held a hover 0.3-0.5 m off. Sent
// with the setpoint's velocity, the disagreement cancels out of the position loop.
//
// Measured from LOCAL_POSITION_NED alone (its position and velocity of one moment, both the estimator's):
// the displacement the velocity predicts against the one that came, over a sliding time constant. A jump
// (an estimator reset, a lost sample's gap) is no disagreement and is left out.
#include <optional>

#include "cf/common/geometry.hpp"

namespace cf::ual {

struct EstimateDisagreementSettings {
  bool enabled = true;
  double time_constant = 1.0;  // s over which the disagreement is averaged
  double max_speed = 1.0;      // m/s: the most of it fed forward (a worse estimator is not flown round)
  double dead_band = 0.05;     // m/s taken off it: the samples' own timing (a position a step older than
                               // its stamp) disagrees by a few centimetres a second, and sent on that
                               // jiggles the vehicle
  double max_gap = 0.25;       // s between samples beyond which nothing is compared
  double max_jump = 0.25;      // m a sample's displacement may differ from its velocity's (beyond: a reset)
};

class EstimateDisagreement {
 public:
  explicit EstimateDisagreement(const EstimateDisagreementSettings& s) : s_(s) {}
  // One estimate: its time (s, the autopilot's clock), position and velocity, in any one frame.
  void add(double time, const Vec3& position, const Vec3& velocity);
  // The velocity estimate minus the position's change (the frame of add()), dead_band shorter and at
  // most max_speed long; zero when off or until half a time constant's samples came.
  [[nodiscard]] Vec3 velocity() const;
  void reset();

 private:
  struct Sample {
    double time;
    Vec3 position;
    Vec3 velocity;
  };
  EstimateDisagreementSettings s_;
  std::optional<Sample> last_;
  Vec3 displacement_gap_ = Vec3::Zero();  // decayed sum of (velocity x dt - displacement), m
  double weight_ = 0.0;                   // decayed sum of dt, s
};

}  // namespace cf::ual
