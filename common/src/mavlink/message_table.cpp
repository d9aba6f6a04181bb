#include "cf/common/mavlink/message_table.hpp"

#include <algorithm>
#include <array>

namespace cf::mavlink {
namespace {

// CRC_EXTRA is the CRC of the message's name and its base fields' types and names in wire order (largest
// type first), folded to a byte; computed from mavlink/message_definitions/v1.0/common.xml.
constexpr std::array<MessageInfo, 20> kMessages{{
    {0, "HEARTBEAT", 50, 9, 9},
    {1, "SYS_STATUS", 124, 31, 43},
    {24, "GPS_RAW_INT", 24, 30, 52},
    {31, "ATTITUDE_QUATERNION", 246, 32, 48},
    {32, "LOCAL_POSITION_NED", 185, 28, 28},
    {33, "GLOBAL_POSITION_INT", 104, 28, 28},
    {44, "MISSION_COUNT", 221, 4, 9},
    {47, "MISSION_ACK", 153, 3, 8},
    {51, "MISSION_REQUEST_INT", 196, 4, 5},
    {73, "MISSION_ITEM_INT", 38, 37, 38},
    {76, "COMMAND_LONG", 152, 33, 33},
    {77, "COMMAND_ACK", 143, 3, 10},
    {84, "SET_POSITION_TARGET_LOCAL_NED", 143, 53, 53},
    {147, "BATTERY_STATUS", 154, 36, 54},
    {242, "HOME_POSITION", 104, 52, 60},
    {245, "EXTENDED_SYS_STATE", 130, 2, 2},
    {253, "STATUSTEXT", 83, 51, 54},
    {282, "GIMBAL_MANAGER_SET_ATTITUDE", 123, 35, 35},
    {285, "GIMBAL_DEVICE_ATTITUDE_STATUS", 137, 40, 49},
    {287, "GIMBAL_MANAGER_SET_PITCHYAW", 1, 23, 23},
}};

}  // namespace

std::span<const MessageInfo> messages() {
  return kMessages;
}

const MessageInfo* find_message(std::uint32_t id) {
  const auto it = std::find_if(kMessages.begin(), kMessages.end(), [&](const MessageInfo& m) { return m.id == id; });
  return it == kMessages.end() ? nullptr : &*it;
}

}  // namespace cf::mavlink
