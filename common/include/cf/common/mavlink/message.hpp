#pragma once
// A MAVLink message as the code that speaks the protocol handles it: built from field names and values,
// read by field name. Names are common.xml's; a name a message does not have is an error when building
// and reads as zero (the table's self-check test knows every name the code uses).
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/message_table.hpp"
#include "cf/common/result.hpp"

namespace cf::mavlink {

struct FieldValue {
  std::string_view name;
  double value;
  std::size_t index = 0;  // an array's element
};

// A frame of message `name` with these fields set and the others zero (sequence and ids are the
// sender's to fill). An error names the message and the field.
Result<Frame> make_frame(std::string_view name, std::initializer_list<FieldValue> fields);

// A received frame of a known message, read by field name.
class Message {
 public:
  explicit Message(const Frame& frame);
  [[nodiscard]] bool known() const { return info_ != nullptr; }
  [[nodiscard]] std::string_view name() const;
  [[nodiscard]] std::uint32_t id() const { return frame_.message_id; }
  [[nodiscard]] std::uint8_t system_id() const { return frame_.system_id; }
  [[nodiscard]] std::uint8_t component_id() const { return frame_.component_id; }
  [[nodiscard]] double get(std::string_view field, std::size_t index = 0) const;
  [[nodiscard]] std::string text(std::string_view field) const;

 private:
  const Frame& frame_;
  const MessageInfo* info_;
};

}  // namespace cf::mavlink
