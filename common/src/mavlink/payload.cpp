#include "cf/common/mavlink/payload.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

namespace cf::mavlink {
namespace {

static_assert(std::endian::native == std::endian::little, "fields are copied as MAVLink lays them out");

// Calls f with a value of the C++ type a field has (a char is a byte).
template <typename F>
auto with_type(FieldType t, F&& f) {
  switch (t) {
    case FieldType::I8:
      return f(std::int8_t{});
    case FieldType::U16:
      return f(std::uint16_t{});
    case FieldType::I16:
      return f(std::int16_t{});
    case FieldType::U32:
      return f(std::uint32_t{});
    case FieldType::I32:
      return f(std::int32_t{});
    case FieldType::U64:
      return f(std::uint64_t{});
    case FieldType::I64:
      return f(std::int64_t{});
    case FieldType::F32:
      return f(float{});
    case FieldType::F64:
      return f(double{});
    case FieldType::U8:
    case FieldType::Char:
      break;
  }
  return f(std::uint8_t{});
}

Result<FieldSlot> slot(const MessageInfo& m, std::string_view field, std::size_t index) {
  const auto s = find_field(m, field);
  if (!s) return make_error(std::string(m.name) + " has no field '" + std::string(field) + "'");
  if (index >= s->count) {
    return make_error(std::string(m.name) + "." + std::string(field) + ": index " + std::to_string(index) +
                      " beyond its " + std::to_string(s->count));
  }
  return FieldSlot{s->offset + index * size_of(s->type), s->type, s->count};
}

template <typename I>
bool fits(double v) {
  return std::isfinite(v) && std::nearbyint(v) >= static_cast<double>(std::numeric_limits<I>::min()) &&
         std::nearbyint(v) <= static_cast<double>(std::numeric_limits<I>::max());
}

template <typename V>
void put(std::vector<std::uint8_t>& out, std::size_t at, V v) {
  std::uint8_t raw[sizeof(V)];
  std::memcpy(raw, &v, sizeof(V));
  for (std::size_t i = 0; i < sizeof(V); ++i) out[at + i] = raw[i];
}

template <typename V>
V take(std::span<const std::uint8_t> in, std::size_t at) {
  std::uint8_t raw[sizeof(V)] = {};
  for (std::size_t i = 0; i < sizeof(V); ++i) raw[i] = at + i < in.size() ? in[at + i] : 0;
  V v;
  std::memcpy(&v, raw, sizeof(V));
  return v;
}

template <typename I>
Status put_integer(std::vector<std::uint8_t>& out, std::size_t at, double v, std::string_view what) {
  if (!fits<I>(v)) return make_error(std::string(what) + ": " + std::to_string(v) + " does not fit");
  put(out, at, static_cast<I>(std::nearbyint(v)));
  return {};
}

}  // namespace

PayloadWriter::PayloadWriter(const MessageInfo& message) : message_(message), bytes_(message.max_length, 0) {}

Status PayloadWriter::set(std::string_view field, double value, std::size_t index) {
  const auto s = slot(message_, field, index);
  if (!s) return s.error();
  const std::string what = std::string(message_.name) + "." + std::string(field);
  return with_type(s->type, [&](auto zero) -> Status {
    using V = decltype(zero);
    if constexpr (std::is_floating_point_v<V>) {
      put(bytes_, s->offset, static_cast<V>(value));  // NaN is meaningful (MAVLink's "not set")
      return {};
    } else {
      return put_integer<V>(bytes_, s->offset, value, what);
    }
  });
}

Status PayloadWriter::set_text(std::string_view field, std::string_view text) {
  const auto s = slot(message_, field, 0);
  if (!s) return s.error();
  if (s->type != FieldType::Char)
    return make_error(std::string(message_.name) + "." + std::string(field) + " is not text");
  if (text.size() > s->count) {
    return make_error(std::string(message_.name) + "." + std::string(field) + ": " + std::to_string(text.size()) +
                      " characters, at most " + std::to_string(s->count));
  }
  for (std::size_t i = 0; i < s->count; ++i)
    bytes_[s->offset + i] = i < text.size() ? static_cast<std::uint8_t>(text[i]) : 0;
  return {};
}

PayloadReader::PayloadReader(const MessageInfo& message, std::span<const std::uint8_t> payload)
    : message_(message), payload_(payload) {}

Result<double> PayloadReader::get(std::string_view field, std::size_t index) const {
  const auto s = slot(message_, field, index);
  if (!s) return s.error();
  return with_type(s->type, [&](auto zero) -> Result<double> {
    return static_cast<double>(take<decltype(zero)>(payload_, s->offset));
  });
}

Result<std::string> PayloadReader::text(std::string_view field) const {
  const auto s = slot(message_, field, 0);
  if (!s) return s.error();
  std::string out;
  for (std::size_t i = 0; i < s->count; ++i) {
    const std::uint8_t c = s->offset + i < payload_.size() ? payload_[s->offset + i] : 0;
    if (c == 0) break;
    out.push_back(static_cast<char>(c));
  }
  return out;
}

}  // namespace cf::mavlink
