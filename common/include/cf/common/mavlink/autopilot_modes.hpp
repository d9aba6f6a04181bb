#pragma once
// The flight modes of the two autopilots cinefleet flies, as each puts them in HEARTBEAT.custom_mode and
// takes them in MAV_CMD_DO_SET_MODE: PX4 packs a main and a sub mode (px4_custom_mode.h), ArduPilot
// Copter numbers its modes (Copter's mode.h). Only the modes the vehicle layer uses or must recognise.
#include <cstdint>
#include <optional>
#include <string>

namespace cf::mavlink {

enum class Autopilot { Px4, ArduPilot };
const char* to_string(Autopilot a);
// From HEARTBEAT.autopilot: nothing for one cinefleet does not fly.
std::optional<Autopilot> autopilot_of(std::uint8_t heartbeat_autopilot);
std::uint8_t heartbeat_autopilot(Autopilot a);

// What cinefleet asks an autopilot to do, whatever the autopilot calls it.
enum class FlightMode {
  Other,     // a mode cinefleet did not ask for (a pilot's, a failsafe's)
  Takeoff,   // PX4 AUTO.TAKEOFF (ArduPilot takes off in GUIDED)
  Offboard,  // the companion's setpoints: PX4 OFFBOARD, ArduPilot GUIDED
  Hold,      // PX4 AUTO.LOITER, ArduPilot BRAKE
  Land,      // PX4 AUTO.LAND, ArduPilot LAND
  Return,    // PX4 AUTO.RTL, ArduPilot RTL
};
const char* to_string(FlightMode m);

// HEARTBEAT.custom_mode of a mode; nothing where the autopilot has no such mode of its own.
std::optional<std::uint32_t> custom_mode(Autopilot a, FlightMode m);
FlightMode flight_mode(Autopilot a, std::uint32_t custom_mode);
// The autopilot's own name of a custom mode ("AUTO.LOITER", "GUIDED"), for logs.
std::string mode_name(Autopilot a, std::uint32_t custom_mode);

// MAV_CMD_DO_SET_MODE's params 2 and 3 for a custom mode (PX4: main and sub mode; ArduPilot: the mode).
struct SetModeParams {
  float custom_mode = 0;
  float custom_sub_mode = 0;
};
SetModeParams set_mode_params(Autopilot a, std::uint32_t custom_mode);
std::uint32_t custom_mode_of(Autopilot a, const SetModeParams& p);

}  // namespace cf::mavlink
