#pragma once
// ual.timing.<autopilot>.* read and checked: how long the vehicle takes off, lands and speeds up.
#include <string>

#include "cf/common/config.hpp"
#include "cf/common/mission/vehicle_timing.hpp"

namespace cf::ual {

// The figures of `autopilot` ("simulator", "px4", "ardupilot"); an error names the key out of range.
Result<VehicleTiming> read_vehicle_timing(const Config& config, const std::string& autopilot);

}  // namespace cf::ual
