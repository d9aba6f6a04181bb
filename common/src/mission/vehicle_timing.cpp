#include "cf/common/mission/vehicle_timing.hpp"

#include <algorithm>
#include <cmath>

namespace cf {

bool VehicleTiming::operator==(const VehicleTiming& o) const {
  return takeoff_delay == o.takeoff_delay && climb_rate == o.climb_rate && acceleration == o.acceleration &&
         landing_speed == o.landing_speed && landing_speed_low == o.landing_speed_low &&
         landing_low_altitude == o.landing_low_altitude && landing_delay == o.landing_delay &&
         arrival_delay == o.arrival_delay;
}

double start_stop_time(double length, double speed, double acceleration) {
  if (length <= 0.0 || speed <= 0.0 || acceleration <= 0.0) return 0.0;
  const double ramp = speed * speed / acceleration;  // the distance of speeding up plus slowing down
  if (length >= ramp) return speed / acceleration;
  return 2.0 * std::sqrt(length / acceleration) - length / speed;
}

double takeoff_time(const VehicleTiming& t, double height) {
  return t.takeoff_delay + height / t.climb_rate + start_stop_time(height, t.climb_rate, t.acceleration);
}

double landing_time(const VehicleTiming& t, double height) {
  const double low = std::clamp(t.landing_low_altitude, 0.0, std::max(height, 0.0));
  return t.landing_delay + std::max(height - low, 0.0) / t.landing_speed + low / t.landing_speed_low;
}

std::string check(const VehicleTiming& t, const std::string& prefix) {
  const auto bad = [&](const char* key, double v) {
    return prefix + "." + key + ": " + std::to_string(v) + " (must be above 0)";
  };
  if (!(t.climb_rate > 0)) return bad("climb_rate", t.climb_rate);
  if (!(t.acceleration > 0)) return bad("acceleration", t.acceleration);
  if (!(t.landing_speed > 0)) return bad("landing_speed", t.landing_speed);
  if (!(t.landing_speed_low > 0)) return bad("landing_speed_low", t.landing_speed_low);
  if (!(t.takeoff_delay >= 0) || !(t.landing_delay >= 0) || !(t.landing_low_altitude >= 0) || !(t.arrival_delay >= 0))
    return prefix + ": takeoff_delay, landing_delay, landing_low_altitude and arrival_delay must be 0 or more";
  return {};
}

}  // namespace cf
