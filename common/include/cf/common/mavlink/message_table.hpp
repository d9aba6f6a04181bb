#pragma once
// The MAVLink messages cinefleet speaks (common.xml), in one table: id, name, CRC_EXTRA and the payload's
// length without and with its extension fields. A frame of any other id is dropped and counted.
#include <cstdint>
#include <span>
#include <string_view>

namespace cf::mavlink {

struct MessageInfo {
  std::uint32_t id;
  std::string_view name;
  std::uint8_t crc_extra;
  std::uint8_t min_length;  // bytes of the fields every version has
  std::uint8_t max_length;  // with the extensions
};

std::span<const MessageInfo> messages();
// Nothing for an id not in the table.
const MessageInfo* find_message(std::uint32_t id);

}  // namespace cf::mavlink
