#pragma once
// How long a vehicle takes to take off, to land and to change its speed: the planner's figures for a
// drone. Each drone's vehicle layer announces them for the autopilot it flies (the simulator's, PX4's or
// ArduPilot's, as measured on each firmware and configurable per host), so that a plan's times are the
// vehicle's, not a model's: ArduPilot spools up for seconds before it climbs and lands at 0.5 m/s below
// 10 m; PX4 ramps its take-off and slows its landing in steps.
#include <string>

namespace cf {

struct VehicleTiming {
  double takeoff_delay = 0.0;               // s from the order to the climb (arming, spool-up)
  double climb_rate = 2.0;                  // m/s, the take-off's and a go-to's climbs
  double acceleration = 3.5;                // m/s^2 it speeds up and slows down at
  double landing_speed = 1.0;               // m/s, above landing_low_altitude
  double landing_speed_low = 1.0;           // m/s, below it
  double landing_low_altitude = 0.0;        // m above the ground
  double landing_delay = 0.0;               // s from touching down to disarmed
  double arrival_delay = 0.0;               // s a go-to takes beyond its move to settle where it stops
  std::string source = "planner defaults";  // whose figures: "the simulator", "ardupilot (host file)" ...

  bool operator==(const VehicleTiming& o) const;
};

// Time a move of `length` at `speed` loses to setting off from a hover and stopping in one at
// `acceleration`: speed / acceleration, less on a move too short to reach its speed.
double start_stop_time(double length, double speed, double acceleration);
// From the order to take off to `height` above the ground, reached.
double takeoff_time(const VehicleTiming& t, double height);
// From the order to land at `height` above the ground to disarmed.
double landing_time(const VehicleTiming& t, double height);
// An error naming the first figure out of range ("ual.timing.px4.climb_rate: ..."), or empty.
std::string check(const VehicleTiming& t, const std::string& prefix);

}  // namespace cf
