#pragma once
// The MAVLink messages cinefleet speaks (common.xml, and ardupilotmega.xml's EKF_STATUS_REPORT), in one
// table: id, name, CRC_EXTRA, the payload's length without and with its extension fields, and its fields
// in wire order (the base fields by type size, largest first, then the extensions as declared). A frame
// of any other id is skipped whole and counted.
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace cf::mavlink {

enum class FieldType : std::uint8_t { U8, I8, Char, U16, I16, U32, I32, F32, U64, I64, F64 };
std::size_t size_of(FieldType t);
std::string_view c_name(FieldType t);  // as common.xml spells it ("uint16_t"): CRC_EXTRA hashes it

struct Field {
  std::string_view name;
  FieldType type;
  std::uint8_t count;  // 1, or an array's length
  bool extension;
};

struct MessageInfo {
  std::uint32_t id;
  std::string_view name;
  std::uint8_t crc_extra;
  std::uint8_t min_length;  // bytes of the fields every version has
  std::uint8_t max_length;  // with the extensions
  std::span<const Field> fields;
};

std::span<const MessageInfo> messages();
// Nothing for an id or a name not in the table.
const MessageInfo* find_message(std::uint32_t id);
const MessageInfo* find_message(std::string_view name);

struct FieldSlot {
  std::size_t offset;
  FieldType type;
  std::uint8_t count;
};
// Where a field lies in the message's payload; nothing for a name it does not have.
std::optional<FieldSlot> find_field(const MessageInfo& message, std::string_view field);

}  // namespace cf::mavlink
