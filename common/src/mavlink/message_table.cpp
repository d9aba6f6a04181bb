#include "cf/common/mavlink/message_table.hpp"

#include <algorithm>
#include <array>

namespace cf::mavlink {
namespace {

using T = FieldType;

// From mavlink/message_definitions/v1.0/common.xml (and minimal.xml for HEARTBEAT).
constexpr Field kHeartbeat[] = {
    {"custom_mode", T::U32, 1, false}, {"type", T::U8, 1, false},          {"autopilot", T::U8, 1, false},
    {"base_mode", T::U8, 1, false},    {"system_status", T::U8, 1, false}, {"mavlink_version", T::U8, 1, false},
};
constexpr Field kSysStatus[] = {
    {"onboard_control_sensors_present", T::U32, 1, false},
    {"onboard_control_sensors_enabled", T::U32, 1, false},
    {"onboard_control_sensors_health", T::U32, 1, false},
    {"load", T::U16, 1, false},
    {"voltage_battery", T::U16, 1, false},
    {"current_battery", T::I16, 1, false},
    {"drop_rate_comm", T::U16, 1, false},
    {"errors_comm", T::U16, 1, false},
    {"errors_count1", T::U16, 1, false},
    {"errors_count2", T::U16, 1, false},
    {"errors_count3", T::U16, 1, false},
    {"errors_count4", T::U16, 1, false},
    {"battery_remaining", T::I8, 1, false},
    {"onboard_control_sensors_present_extended", T::U32, 1, true},
    {"onboard_control_sensors_enabled_extended", T::U32, 1, true},
    {"onboard_control_sensors_health_extended", T::U32, 1, true},
};
constexpr Field kGpsRawInt[] = {
    {"time_usec", T::U64, 1, false},    {"lat", T::I32, 1, false},
    {"lon", T::I32, 1, false},          {"alt", T::I32, 1, false},
    {"eph", T::U16, 1, false},          {"epv", T::U16, 1, false},
    {"vel", T::U16, 1, false},          {"cog", T::U16, 1, false},
    {"fix_type", T::U8, 1, false},      {"satellites_visible", T::U8, 1, false},
    {"alt_ellipsoid", T::I32, 1, true}, {"h_acc", T::U32, 1, true},
    {"v_acc", T::U32, 1, true},         {"vel_acc", T::U32, 1, true},
    {"hdg_acc", T::U32, 1, true},       {"yaw", T::U16, 1, true},
};
constexpr Field kAttitudeQuaternion[] = {
    {"time_boot_ms", T::U32, 1, false}, {"q1", T::F32, 1, false},       {"q2", T::F32, 1, false},
    {"q3", T::F32, 1, false},           {"q4", T::F32, 1, false},       {"rollspeed", T::F32, 1, false},
    {"pitchspeed", T::F32, 1, false},   {"yawspeed", T::F32, 1, false}, {"repr_offset_q", T::F32, 4, true},
};
constexpr Field kLocalPositionNed[] = {
    {"time_boot_ms", T::U32, 1, false}, {"x", T::F32, 1, false},  {"y", T::F32, 1, false},  {"z", T::F32, 1, false},
    {"vx", T::F32, 1, false},           {"vy", T::F32, 1, false}, {"vz", T::F32, 1, false},
};
constexpr Field kGlobalPositionInt[] = {
    {"time_boot_ms", T::U32, 1, false}, {"lat", T::I32, 1, false},          {"lon", T::I32, 1, false},
    {"alt", T::I32, 1, false},          {"relative_alt", T::I32, 1, false}, {"vx", T::I16, 1, false},
    {"vy", T::I16, 1, false},           {"vz", T::I16, 1, false},           {"hdg", T::U16, 1, false},
};
constexpr Field kMissionCount[] = {
    {"count", T::U16, 1, false},      {"target_system", T::U8, 1, false}, {"target_component", T::U8, 1, false},
    {"mission_type", T::U8, 1, true}, {"opaque_id", T::U32, 1, true},
};
constexpr Field kMissionAck[] = {
    {"target_system", T::U8, 1, false}, {"target_component", T::U8, 1, false}, {"type", T::U8, 1, false},
    {"mission_type", T::U8, 1, true},   {"opaque_id", T::U32, 1, true},
};
constexpr Field kMissionRequestInt[] = {
    {"seq", T::U16, 1, false},
    {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false},
    {"mission_type", T::U8, 1, true},
};
// A parameter read (how the autopilot's mount drives its gimbal) and set (a test's autopilot clock).
constexpr Field kParamRequestRead[] = {
    {"param_index", T::I16, 1, false},
    {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false},
    {"param_id", T::Char, 16, false},
};
constexpr Field kParamValue[] = {
    {"param_value", T::F32, 1, false}, {"param_count", T::U16, 1, false}, {"param_index", T::U16, 1, false},
    {"param_id", T::Char, 16, false},  {"param_type", T::U8, 1, false},
};
constexpr Field kParamSet[] = {
    {"param_value", T::F32, 1, false}, {"target_system", T::U8, 1, false}, {"target_component", T::U8, 1, false},
    {"param_id", T::Char, 16, false},  {"param_type", T::U8, 1, false},
};
// MISSION_REQUEST asks for an item as MISSION_REQUEST_INT does; ArduPilot and PX4 (until it has had an INT
// item) ask with it.
constexpr Field kMissionRequest[] = {
    {"seq", T::U16, 1, false},
    {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false},
    {"mission_type", T::U8, 1, true},
};
constexpr Field kMissionItemInt[] = {
    {"param1", T::F32, 1, false},
    {"param2", T::F32, 1, false},
    {"param3", T::F32, 1, false},
    {"param4", T::F32, 1, false},
    {"x", T::I32, 1, false},
    {"y", T::I32, 1, false},
    {"z", T::F32, 1, false},
    {"seq", T::U16, 1, false},
    {"command", T::U16, 1, false},
    {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false},
    {"frame", T::U8, 1, false},
    {"current", T::U8, 1, false},
    {"autocontinue", T::U8, 1, false},
    {"mission_type", T::U8, 1, true},
};
constexpr Field kCommandLong[] = {
    {"param1", T::F32, 1, false},          {"param2", T::F32, 1, false},      {"param3", T::F32, 1, false},
    {"param4", T::F32, 1, false},          {"param5", T::F32, 1, false},      {"param6", T::F32, 1, false},
    {"param7", T::F32, 1, false},          {"command", T::U16, 1, false},     {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false}, {"confirmation", T::U8, 1, false},
};
constexpr Field kCommandAck[] = {
    {"command", T::U16, 1, false},      {"result", T::U8, 1, false},       {"progress", T::U8, 1, true},
    {"result_param2", T::I32, 1, true}, {"target_system", T::U8, 1, true}, {"target_component", T::U8, 1, true},
};
constexpr Field kSetPositionTargetLocalNed[] = {
    {"time_boot_ms", T::U32, 1, false},
    {"x", T::F32, 1, false},
    {"y", T::F32, 1, false},
    {"z", T::F32, 1, false},
    {"vx", T::F32, 1, false},
    {"vy", T::F32, 1, false},
    {"vz", T::F32, 1, false},
    {"afx", T::F32, 1, false},
    {"afy", T::F32, 1, false},
    {"afz", T::F32, 1, false},
    {"yaw", T::F32, 1, false},
    {"yaw_rate", T::F32, 1, false},
    {"type_mask", T::U16, 1, false},
    {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false},
    {"coordinate_frame", T::U8, 1, false},
};
constexpr Field kBatteryStatus[] = {
    {"current_consumed", T::I32, 1, false},
    {"energy_consumed", T::I32, 1, false},
    {"temperature", T::I16, 1, false},
    {"voltages", T::U16, 10, false},
    {"current_battery", T::I16, 1, false},
    {"id", T::U8, 1, false},
    {"battery_function", T::U8, 1, false},
    {"type", T::U8, 1, false},
    {"battery_remaining", T::I8, 1, false},
    {"time_remaining", T::I32, 1, true},
    {"charge_state", T::U8, 1, true},
    {"voltages_ext", T::U16, 4, true},
    {"mode", T::U8, 1, true},
    {"fault_bitmask", T::U32, 1, true},
};
constexpr Field kHomePosition[] = {
    {"latitude", T::I32, 1, false},   {"longitude", T::I32, 1, false},  {"altitude", T::I32, 1, false},
    {"x", T::F32, 1, false},          {"y", T::F32, 1, false},          {"z", T::F32, 1, false},
    {"q", T::F32, 4, false},          {"approach_x", T::F32, 1, false}, {"approach_y", T::F32, 1, false},
    {"approach_z", T::F32, 1, false}, {"time_usec", T::U64, 1, true},
};
constexpr Field kExtendedSysState[] = {
    {"vtol_state", T::U8, 1, false},
    {"landed_state", T::U8, 1, false},
};
constexpr Field kStatustext[] = {
    {"severity", T::U8, 1, false},
    {"text", T::Char, 50, false},
    {"id", T::U16, 1, true},
    {"chunk_seq", T::U8, 1, true},
};
constexpr Field kGimbalManagerSetAttitude[] = {
    {"flags", T::U32, 1, false},
    {"q", T::F32, 4, false},
    {"angular_velocity_x", T::F32, 1, false},
    {"angular_velocity_y", T::F32, 1, false},
    {"angular_velocity_z", T::F32, 1, false},
    {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false},
    {"gimbal_device_id", T::U8, 1, false},
};
constexpr Field kGimbalDeviceAttitudeStatus[] = {
    {"time_boot_ms", T::U32, 1, false},
    {"q", T::F32, 4, false},
    {"angular_velocity_x", T::F32, 1, false},
    {"angular_velocity_y", T::F32, 1, false},
    {"angular_velocity_z", T::F32, 1, false},
    {"failure_flags", T::U32, 1, false},
    {"flags", T::U16, 1, false},
    {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false},
    {"delta_yaw", T::F32, 1, true},
    {"delta_yaw_velocity", T::F32, 1, true},
    {"gimbal_device_id", T::U8, 1, true},
};
constexpr Field kGimbalManagerSetPitchyaw[] = {
    {"flags", T::U32, 1, false},           {"pitch", T::F32, 1, false},           {"yaw", T::F32, 1, false},
    {"pitch_rate", T::F32, 1, false},      {"yaw_rate", T::F32, 1, false},        {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false}, {"gimbal_device_id", T::U8, 1, false},
};

// ardupilotmega.xml: the EKF's health, which ArduPilot reports instead of common.xml's ESTIMATOR_STATUS.
constexpr Field kEkfStatusReport[] = {
    {"velocity_variance", T::F32, 1, false},    {"pos_horiz_variance", T::F32, 1, false},
    {"pos_vert_variance", T::F32, 1, false},    {"compass_variance", T::F32, 1, false},
    {"terrain_alt_variance", T::F32, 1, false}, {"flags", T::U16, 1, false},
    {"airspeed_variance", T::F32, 1, true},
};
constexpr Field kGimbalManagerInformation[] = {
    {"time_boot_ms", T::U32, 1, false}, {"cap_flags", T::U32, 1, false}, {"roll_min", T::F32, 1, false},
    {"roll_max", T::F32, 1, false},     {"pitch_min", T::F32, 1, false}, {"pitch_max", T::F32, 1, false},
    {"yaw_min", T::F32, 1, false},      {"yaw_max", T::F32, 1, false},   {"gimbal_device_id", T::U8, 1, false},
};
constexpr Field kGimbalManagerStatus[] = {
    {"time_boot_ms", T::U32, 1, false},
    {"flags", T::U32, 1, false},
    {"gimbal_device_id", T::U8, 1, false},
    {"primary_control_sysid", T::U8, 1, false},
    {"primary_control_compid", T::U8, 1, false},
    {"secondary_control_sysid", T::U8, 1, false},
    {"secondary_control_compid", T::U8, 1, false},
};
constexpr Field kEvent[] = {
    {"id", T::U32, 1, false},
    {"event_time_boot_ms", T::U32, 1, false},
    {"sequence", T::U16, 1, false},
    {"destination_component", T::U8, 1, false},
    {"destination_system", T::U8, 1, false},
    {"log_levels", T::U8, 1, false},
    {"arguments", T::U8, 40, false},
};
constexpr Field kCurrentEventSequence[] = {
    {"sequence", T::U16, 1, false},
    {"flags", T::U8, 1, false},
};
constexpr Field kRequestEvent[] = {
    {"first_sequence", T::U16, 1, false},
    {"last_sequence", T::U16, 1, false},
    {"target_system", T::U8, 1, false},
    {"target_component", T::U8, 1, false},
};
constexpr Field kCurrentMode[] = {
    {"custom_mode", T::U32, 1, false},
    {"intended_custom_mode", T::U32, 1, false},
    {"standard_mode", T::U8, 1, false},
};

// CRC_EXTRA is the CRC of the message's name and its base fields' types and names in wire order, folded
// to a byte (mavlink_table_test recomputes each from the fields above).
constexpr std::array<MessageInfo, 31> kMessages{{
    {0, "HEARTBEAT", 50, 9, 9, kHeartbeat},
    {1, "SYS_STATUS", 124, 31, 43, kSysStatus},
    {20, "PARAM_REQUEST_READ", 214, 20, 20, kParamRequestRead},
    {22, "PARAM_VALUE", 220, 25, 25, kParamValue},
    {23, "PARAM_SET", 168, 23, 23, kParamSet},
    {24, "GPS_RAW_INT", 24, 30, 52, kGpsRawInt},
    {31, "ATTITUDE_QUATERNION", 246, 32, 48, kAttitudeQuaternion},
    {32, "LOCAL_POSITION_NED", 185, 28, 28, kLocalPositionNed},
    {33, "GLOBAL_POSITION_INT", 104, 28, 28, kGlobalPositionInt},
    {40, "MISSION_REQUEST", 230, 4, 5, kMissionRequest},
    {44, "MISSION_COUNT", 221, 4, 9, kMissionCount},
    {47, "MISSION_ACK", 153, 3, 8, kMissionAck},
    {51, "MISSION_REQUEST_INT", 196, 4, 5, kMissionRequestInt},
    {73, "MISSION_ITEM_INT", 38, 37, 38, kMissionItemInt},
    {76, "COMMAND_LONG", 152, 33, 33, kCommandLong},
    {77, "COMMAND_ACK", 143, 3, 10, kCommandAck},
    {84, "SET_POSITION_TARGET_LOCAL_NED", 143, 53, 53, kSetPositionTargetLocalNed},
    {147, "BATTERY_STATUS", 154, 36, 54, kBatteryStatus},
    {193, "EKF_STATUS_REPORT", 71, 22, 26, kEkfStatusReport},
    {242, "HOME_POSITION", 104, 52, 60, kHomePosition},
    {245, "EXTENDED_SYS_STATE", 130, 2, 2, kExtendedSysState},
    {253, "STATUSTEXT", 83, 51, 54, kStatustext},
    {280, "GIMBAL_MANAGER_INFORMATION", 70, 33, 33, kGimbalManagerInformation},
    {281, "GIMBAL_MANAGER_STATUS", 48, 13, 13, kGimbalManagerStatus},
    {282, "GIMBAL_MANAGER_SET_ATTITUDE", 123, 35, 35, kGimbalManagerSetAttitude},
    {285, "GIMBAL_DEVICE_ATTITUDE_STATUS", 137, 40, 49, kGimbalDeviceAttitudeStatus},
    {287, "GIMBAL_MANAGER_SET_PITCHYAW", 1, 23, 23, kGimbalManagerSetPitchyaw},
    {410, "EVENT", 160, 53, 53, kEvent},
    {411, "CURRENT_EVENT_SEQUENCE", 106, 3, 3, kCurrentEventSequence},
    {412, "REQUEST_EVENT", 33, 6, 6, kRequestEvent},
    {436, "CURRENT_MODE", 193, 9, 9, kCurrentMode},
}};

}  // namespace

namespace {

struct TypeInfo {
  std::size_t size;
  std::string_view c_name;
};
// In FieldType's order.
constexpr std::array<TypeInfo, 11> kTypes{{{1, "uint8_t"},
                                           {1, "int8_t"},
                                           {1, "char"},
                                           {2, "uint16_t"},
                                           {2, "int16_t"},
                                           {4, "uint32_t"},
                                           {4, "int32_t"},
                                           {4, "float"},
                                           {8, "uint64_t"},
                                           {8, "int64_t"},
                                           {8, "double"}}};
static_assert(static_cast<std::size_t>(FieldType::F64) + 1 == kTypes.size());

}  // namespace

std::size_t size_of(FieldType t) {
  return kTypes[static_cast<std::size_t>(t)].size;
}

std::string_view c_name(FieldType t) {
  return kTypes[static_cast<std::size_t>(t)].c_name;
}

std::span<const MessageInfo> messages() {
  return kMessages;
}

const MessageInfo* find_message(std::uint32_t id) {
  const auto it = std::find_if(kMessages.begin(), kMessages.end(), [&](const MessageInfo& m) { return m.id == id; });
  return it == kMessages.end() ? nullptr : &*it;
}

const MessageInfo* find_message(std::string_view name) {
  const auto it =
      std::find_if(kMessages.begin(), kMessages.end(), [&](const MessageInfo& m) { return m.name == name; });
  return it == kMessages.end() ? nullptr : &*it;
}

std::optional<FieldSlot> find_field(const MessageInfo& message, std::string_view field) {
  std::size_t offset = 0;
  for (const Field& f : message.fields) {
    if (f.name == field) return FieldSlot{offset, f.type, f.count};
    offset += size_of(f.type) * f.count;
  }
  return std::nullopt;
}

}  // namespace cf::mavlink
