#include "cf/common/mavlink/autopilot_modes.hpp"

#include <array>

#include "cf/common/mavlink/protocol.hpp"

namespace cf::mavlink {
namespace {

// PX4: custom_mode = main << 16 | sub << 24.
constexpr std::uint32_t px4(std::uint32_t main, std::uint32_t sub = 0) {
  return main << 16U | sub << 24U;
}
constexpr std::uint32_t kPx4Auto = 4, kPx4Offboard = 6;
constexpr std::uint32_t kPx4Takeoff = 2, kPx4Loiter = 3, kPx4Rtl = 5, kPx4Land = 6;

struct ModeRow {
  FlightMode mode;
  std::uint32_t px4;
  std::uint32_t ardupilot;
};
// ArduPilot Copter: GUIDED 4, RTL 6, LAND 9, BRAKE 17; it has no take-off mode (0 is STABILIZE).
constexpr std::array<ModeRow, 4> kModes{{
    {FlightMode::Offboard, px4(kPx4Offboard), 4},
    {FlightMode::Hold, px4(kPx4Auto, kPx4Loiter), 17},
    {FlightMode::Land, px4(kPx4Auto, kPx4Land), 9},
    {FlightMode::Return, px4(kPx4Auto, kPx4Rtl), 6},
}};
constexpr std::uint32_t kPx4TakeoffMode = px4(kPx4Auto, kPx4Takeoff);

}  // namespace

const char* to_string(Autopilot a) {
  return a == Autopilot::Px4 ? "px4" : "ardupilot";
}

std::optional<Autopilot> autopilot_of(std::uint8_t heartbeat_autopilot) {
  if (heartbeat_autopilot == kAutopilotPx4) return Autopilot::Px4;
  if (heartbeat_autopilot == kAutopilotArdupilotmega) return Autopilot::ArduPilot;
  return std::nullopt;
}

std::uint8_t heartbeat_autopilot(Autopilot a) {
  return a == Autopilot::Px4 ? kAutopilotPx4 : kAutopilotArdupilotmega;
}

const char* to_string(FlightMode m) {
  switch (m) {
    case FlightMode::Takeoff:
      return "take-off";
    case FlightMode::Offboard:
      return "offboard";
    case FlightMode::Hold:
      return "hold";
    case FlightMode::Land:
      return "land";
    case FlightMode::Return:
      return "return";
    case FlightMode::Other:
      break;
  }
  return "other";
}

std::optional<std::uint32_t> custom_mode(Autopilot a, FlightMode m) {
  if (m == FlightMode::Takeoff)
    return a == Autopilot::Px4 ? std::optional<std::uint32_t>(kPx4TakeoffMode) : std::nullopt;
  for (const auto& row : kModes) {
    if (row.mode == m) return a == Autopilot::Px4 ? row.px4 : row.ardupilot;
  }
  return std::nullopt;
}

FlightMode flight_mode(Autopilot a, std::uint32_t custom) {
  if (a == Autopilot::Px4 && custom == kPx4TakeoffMode) return FlightMode::Takeoff;
  for (const auto& row : kModes) {
    if ((a == Autopilot::Px4 ? row.px4 : row.ardupilot) == custom) return row.mode;
  }
  return FlightMode::Other;
}

std::string mode_name(Autopilot a, std::uint32_t custom) {
  if (a == Autopilot::ArduPilot) {
    static const std::array<const char*, 28> kNames{
        "STABILIZE", "ACRO",     "ALT_HOLD", "AUTO",   "GUIDED",   "LOITER",     "RTL",
        "CIRCLE",    "?8",       "LAND",     "?10",    "DRIFT",    "?12",        "SPORT",
        "FLIP",      "AUTOTUNE", "POSHOLD",  "BRAKE",  "THROW",    "AVOID_ADSB", "GUIDED_NOGPS",
        "SMART_RTL", "FLOWHOLD", "FOLLOW",   "ZIGZAG", "SYSTEMID", "AUTOROTATE", "AUTO_RTL"};
    return custom < kNames.size() ? kNames[custom] : "mode " + std::to_string(custom);
  }
  const std::uint32_t main = custom >> 16U & 0xFFU, sub = custom >> 24U & 0xFFU;
  static const std::array<const char*, 10> kMain{"?",    "MANUAL",   "ALTCTL",     "POSCTL",    "AUTO",
                                                 "ACRO", "OFFBOARD", "STABILIZED", "RATTITUDE", "SIMPLE"};
  static const std::array<const char*, 10> kAuto{"?",   "READY", "TAKEOFF", "LOITER",        "MISSION",
                                                 "RTL", "LAND",  "?7",      "FOLLOW_TARGET", "PRECLAND"};
  std::string name = main < kMain.size() ? kMain[main] : "main " + std::to_string(main);
  if (main == kPx4Auto) name += std::string(".") + (sub < kAuto.size() ? kAuto[sub] : "?");
  return name;
}

SetModeParams set_mode_params(Autopilot a, std::uint32_t custom) {
  if (a == Autopilot::ArduPilot) return {static_cast<float>(custom), 0.0F};
  return {static_cast<float>(custom >> 16U & 0xFFU), static_cast<float>(custom >> 24U & 0xFFU)};
}

std::uint32_t custom_mode_of(Autopilot a, const SetModeParams& p) {
  if (a == Autopilot::ArduPilot) return static_cast<std::uint32_t>(p.custom_mode);
  return px4(static_cast<std::uint32_t>(p.custom_mode), static_cast<std::uint32_t>(p.custom_sub_mode));
}

std::string to_string(CommandResult r) {
  static const std::array<const char*, 7> kNames{"ACCEPTED", "TEMPORARILY_REJECTED", "DENIED",   "UNSUPPORTED",
                                                 "FAILED",   "IN_PROGRESS",          "CANCELLED"};
  const auto i = static_cast<std::size_t>(r);
  return std::string("MAV_RESULT_") + (i < kNames.size() ? kNames[i] : "?") + " (" + std::to_string(i) + ")";
}

std::string mission_result_name(std::uint8_t result) {
  static const std::array<const char*, 16> kNames{"ACCEPTED",
                                                  "ERROR",
                                                  "UNSUPPORTED_FRAME",
                                                  "UNSUPPORTED",
                                                  "NO_SPACE",
                                                  "INVALID",
                                                  "INVALID_PARAM1",
                                                  "INVALID_PARAM2",
                                                  "INVALID_PARAM3",
                                                  "INVALID_PARAM4",
                                                  "INVALID_PARAM5_X",
                                                  "INVALID_PARAM6_Y",
                                                  "INVALID_PARAM7",
                                                  "INVALID_SEQUENCE",
                                                  "DENIED",
                                                  "OPERATION_CANCELLED"};
  return std::string("MAV_MISSION_") + (result < kNames.size() ? kNames[result] : "?") + " (" + std::to_string(result) +
         ")";
}

}  // namespace cf::mavlink
