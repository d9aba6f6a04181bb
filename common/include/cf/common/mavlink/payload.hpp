#pragma once
// A message's payload read and written by field name, at the offsets its table entry gives
// (little-endian, as MAVLink is). Numbers go through double: every MAVLink integer cinefleet uses fits
// its 53 bits (time_usec included, for 285 years). A name the message does not have, an index beyond an
// array or a value outside the field's type is an error, never a write elsewhere.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "cf/common/mavlink/message_table.hpp"
#include "cf/common/result.hpp"

namespace cf::mavlink {

class PayloadWriter {
 public:
  explicit PayloadWriter(const MessageInfo& message);
  Status set(std::string_view field, double value, std::size_t index = 0);
  Status set_text(std::string_view field, std::string_view text);  // a char array, NUL-padded
  // All the fields, extensions included (encode() truncates the trailing zeros).
  [[nodiscard]] const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  const MessageInfo& message_;
  std::vector<std::uint8_t> bytes_;
};

class PayloadReader {
 public:
  // `payload` as the parser returns it (padded to the message's max length); shorter is read as zeros.
  PayloadReader(const MessageInfo& message, std::span<const std::uint8_t> payload);
  [[nodiscard]] Result<double> get(std::string_view field, std::size_t index = 0) const;
  [[nodiscard]] Result<std::string> text(std::string_view field) const;  // up to the first NUL

 private:
  const MessageInfo& message_;
  std::span<const std::uint8_t> payload_;
};

}  // namespace cf::mavlink
