#pragma once
// The values of common.xml's enums that cinefleet uses, by their spec names (MAV_CMD_NAV_TAKEOFF is
// kCmdNavTakeoff), so the code reads as the spec does.
#include <cstdint>
#include <string>

namespace cf::mavlink {

// MAV_CMD
inline constexpr std::uint16_t kCmdNavLand = 21;
inline constexpr std::uint16_t kCmdNavTakeoff = 22;
inline constexpr std::uint16_t kCmdDoSetMode = 176;
inline constexpr std::uint16_t kCmdDoChangeSpeed = 178;
inline constexpr std::uint16_t kCmdComponentArmDisarm = 400;
inline constexpr std::uint16_t kCmdSetMessageInterval = 511;
inline constexpr std::uint16_t kCmdSetCameraZoom = 531;
inline constexpr std::uint16_t kCmdSetCameraFocus = 532;
inline constexpr std::uint16_t kCmdDoGimbalManagerConfigure = 1001;
inline constexpr std::uint16_t kCmdVideoStartCapture = 2500;
inline constexpr std::uint16_t kCmdVideoStopCapture = 2501;
inline constexpr std::uint16_t kCmdNavFencePolygonVertexInclusion = 5001;
inline constexpr std::uint16_t kCmdNavFencePolygonVertexExclusion = 5002;
inline constexpr std::uint16_t kCmdNavFenceCircleInclusion = 5003;
inline constexpr std::uint16_t kCmdNavFenceCircleExclusion = 5004;

// MAV_RESULT
enum class CommandResult : std::uint8_t {
  Accepted = 0,
  TemporarilyRejected = 1,
  Denied = 2,
  Unsupported = 3,
  Failed = 4,
  InProgress = 5,
  Cancelled = 6,
};
std::string to_string(CommandResult r);  // "MAV_RESULT_DENIED (2)"

// MAV_MODE_FLAG
inline constexpr std::uint8_t kModeFlagCustomModeEnabled = 1;
inline constexpr std::uint8_t kModeFlagSafetyArmed = 128;

// MAV_LANDED_STATE
enum class LandedState : std::uint8_t { Undefined = 0, OnGround = 1, InAir = 2, Takeoff = 3, Landing = 4 };

// MAV_TYPE, MAV_AUTOPILOT, MAV_STATE, MAV_COMPONENT
inline constexpr std::uint8_t kTypeQuadrotor = 2;
inline constexpr std::uint8_t kTypeGcs = 6;
inline constexpr std::uint8_t kTypeOnboardController = 18;
inline constexpr std::uint8_t kAutopilotGeneric = 0;
inline constexpr std::uint8_t kAutopilotArdupilotmega = 3;
inline constexpr std::uint8_t kAutopilotInvalid = 8;
inline constexpr std::uint8_t kAutopilotPx4 = 12;
inline constexpr std::uint8_t kStateStandby = 3;
inline constexpr std::uint8_t kStateActive = 4;
inline constexpr std::uint8_t kStateCritical = 5;
inline constexpr std::uint8_t kStateEmergency = 6;
inline constexpr std::uint8_t kCompIdAutopilot1 = 1;
inline constexpr std::uint8_t kCompIdOnboardComputer = 191;
inline constexpr std::uint8_t kCompIdCamera = 100;
inline constexpr std::uint8_t kCompIdGimbal = 154;

// CAMERA_ZOOM_TYPE, SET_FOCUS_TYPE
inline constexpr std::uint8_t kZoomTypeRange = 2;
inline constexpr std::uint8_t kFocusTypeRange = 2;
inline constexpr std::uint8_t kFocusTypeAuto = 4;
// MAV_PARAM_TYPE, and ArduPilot's MNT1_TYPE of a servo mount.
inline constexpr std::uint8_t kParamTypeInt8 = 2;
inline constexpr int kMountTypeServo = 1;

// MAV_FRAME, POSITION_TARGET_TYPEMASK (bits set: ignored)
inline constexpr std::uint8_t kFrameLocalNed = 1;
inline constexpr std::uint16_t kIgnorePosition = 0x7;
inline constexpr std::uint16_t kIgnoreVelocity = 0x38;
inline constexpr std::uint16_t kIgnoreAcceleration = 0x1C0;
inline constexpr std::uint16_t kIgnoreYaw = 0x400;
inline constexpr std::uint16_t kIgnoreYawRate = 0x800;

// MAV_MISSION_TYPE, MAV_MISSION_RESULT, MAV_FRAME for fence vertices
inline constexpr std::uint8_t kMissionTypeFence = 1;
inline constexpr std::uint8_t kMissionAccepted = 0;
inline constexpr std::uint8_t kMissionError = 1;
inline constexpr std::uint8_t kMissionUnsupported = 3;
inline constexpr std::uint8_t kMissionInvalid = 5;
inline constexpr std::uint8_t kMissionDenied = 14;
inline constexpr std::uint8_t kFrameGlobal = 0;
std::string mission_result_name(std::uint8_t result);  // "MAV_MISSION_DENIED (14)"

// GIMBAL_MANAGER_FLAGS and GIMBAL_DEVICE_FLAGS (the same value in both)
inline constexpr std::uint32_t kGimbalYawInEarthFrame = 64;

// MAV_SEVERITY (STATUSTEXT): 0 emergency ... 3 error, 4 warning, 6 info, 7 debug
inline constexpr std::uint8_t kSeverityCritical = 2;
inline constexpr std::uint8_t kSeverityError = 3;
inline constexpr std::uint8_t kSeverityWarning = 4;
inline constexpr std::uint8_t kSeverityInfo = 6;
inline constexpr std::uint8_t kSeverityDebug = 7;
// MAV_BATTERY_CHARGE_STATE: LOW, CRITICAL and EMERGENCY are an autopilot's battery failsafe levels.
inline constexpr int kChargeOk = 1;
inline constexpr int kChargeLow = 2;
inline constexpr int kChargeEmergency = 4;

}  // namespace cf::mavlink
