#pragma once
// Whether an autopilot is ready to arm, from what it streams: a 3-D GPS fix, a position estimate (its
// global position and the local origin cinefleet's setpoints need), its EKF's horizontal position where
// it reports the EKF's flags (ArduPilot's EKF_STATUS_REPORT), and its pre-arm checks where SYS_STATUS
// reports them. An autopilot just switched on has none of these for tens of seconds (ArduPilot's EKF
// takes about 40 s to use the GPS): a take-off waits for them instead of arming into a refusal.
#include <optional>
#include <string>

#include "cf/ual/mavlink/telemetry.hpp"

namespace cf::ual {

// Why it cannot arm yet ("no 3-D GPS fix (fix 1, 0 satellites)"); nothing when it looks ready.
std::optional<std::string> arming_blocker(const Telemetry& telemetry);

}  // namespace cf::ual
