#include "timing_settings.hpp"

namespace cf::ual {

Result<VehicleTiming> read_vehicle_timing(const Config& config, const std::string& autopilot) {
  ConfigReader r(config);
  const std::string k = "ual.timing." + autopilot;
  VehicleTiming t;
  t.takeoff_delay = r.get<double>(k + ".takeoff_delay");
  t.climb_rate = r.get<double>(k + ".climb_rate");
  t.acceleration = r.get<double>(k + ".acceleration");
  t.landing_speed = r.get<double>(k + ".landing_speed");
  t.landing_speed_low = r.get<double>(k + ".landing_speed_low");
  t.landing_low_altitude = r.get<double>(k + ".landing_low_altitude");
  t.landing_delay = r.get<double>(k + ".landing_delay");
  t.arrival_delay = r.get<double>(k + ".arrival_delay");
  if (auto st = r.status(); !st) return st.error();
  if (const std::string why = check(t, k); !why.empty()) return make_error(why);
  t.source = k;
  return t;
}

}  // namespace cf::ual
