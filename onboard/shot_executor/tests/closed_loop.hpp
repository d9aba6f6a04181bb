#pragma once
// The shot executor's closed loop, for its tests: a vehicle model and a shot flown on it from rest,
// measured against the shot's ideal reference.
#include <functional>
#include <optional>

#include "cf/shot_executor/shot_executor.hpp"

namespace cf::executor::test {

// A noise-free vehicle for closed-loop checks: first-order velocity response (tau 0.3 s, 4 m/s^2) and a
// perfect stabilised gimbal (integrates the commanded inertial rate).
struct LoopVehicle {
  VehicleState state;
  Mat3 camera = Mat3::Identity();
  void step(const ExecutorOutputs& out, double dt);
};

struct ShotRun {
  double position_rms = 0;  // after the 2 s settling time
  double pointing_rms_deg = 0;
  double lateness = 0;
  double position_max_from_start = 0;  // over the whole shot, from tau = 0
  double position_rms_whole = 0;       // over the whole shot, from tau = 0
};

// Flies the shot from rest at start_position; with a run-up the drone sets off run_up s before tau = 0.
// While `taken_over` gives a velocity (at shot time tau) the drone flies it whatever the executor
// commands, as when the avoidance gives way.
ShotRun fly(const ShotSpec& shot, const Vec3& start_position, double run_up = 0.0,
            const std::function<std::optional<Vec3>(double)>& taken_over = nullptr);

}  // namespace cf::executor::test
