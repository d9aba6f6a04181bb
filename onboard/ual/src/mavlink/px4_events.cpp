#include "cf/ual/mavlink/px4_events.hpp"

#include <fmt/format.h>
#include <lzma.h>

#include <charconv>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <vector>

namespace cf::ual {

namespace {

using nlohmann::json;

// The whole of an .xz file's contents, decompressed by liblzma (xz's own library).
Result<std::string> unxz(const std::string& packed, const std::string& file) {
  lzma_stream s = LZMA_STREAM_INIT;
  if (lzma_stream_decoder(&s, UINT64_MAX, 0) != LZMA_OK) return make_error(file + ": the xz decoder did not start");
  s.next_in = reinterpret_cast<const std::uint8_t*>(packed.data());
  s.avail_in = packed.size();
  std::string out;
  std::vector<std::uint8_t> chunk(1 << 16);
  lzma_ret r = LZMA_OK;
  while (r == LZMA_OK) {
    s.next_out = chunk.data();
    s.avail_out = chunk.size();
    r = lzma_code(&s, LZMA_FINISH);
    out.append(reinterpret_cast<const char*>(chunk.data()), chunk.size() - s.avail_out);
  }
  lzma_end(&s);
  if (r != LZMA_STREAM_END) return make_error(fmt::format("{}: not a whole xz file (liblzma error {})", file, int(r)));
  return out;
}

// The size of an argument of this integer or float type (0: not one of them).
std::size_t size_of(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes{{"uint8_t", 1},  {"int8_t", 1},   {"uint16_t", 2},
                                                        {"int16_t", 2},  {"uint32_t", 4}, {"int32_t", 4},
                                                        {"uint64_t", 8}, {"int64_t", 8},  {"float", 4}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

// A little-endian integer of `n` bytes, sign-extended for the signed types.
std::int64_t integer_at(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t n, bool is_signed) {
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < n; ++k) v |= static_cast<std::uint64_t>(bytes[at + k]) << (8 * k);
  if (is_signed && n < 8 && (v >> (8 * n - 1)) != 0) v |= ~std::uint64_t{0} << (8 * n);
  return static_cast<std::int64_t>(v);
}

// The enum of PX4's navigation mode groups (a bitfield of 32 bits).
constexpr const char* kModeGroups = "navigation_mode_group_t";

// A key of the metadata's that must be a number (an enum's value, an event's id).
std::optional<std::uint64_t> number_of(const std::string& key) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), v);
  if (ec != std::errc() || end != key.data() + key.size()) return std::nullopt;
  return v;
}

// "px4::navigation_mode_group_t" -> "navigation_mode_group_t": the metadata keys enums without it.
std::string unqualified(const std::string& type) {
  const auto at = type.rfind("::");
  return at == std::string::npos ? type : type.substr(at + 2);
}

}  // namespace

Result<Px4Events> Px4Events::load(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return make_error(file + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  if (file.size() > 3 && file.compare(file.size() - 3, 3, ".xz") == 0) {
    auto plain = unxz(text.str(), file);
    if (!plain) return make_error(plain.error().message);
    return parse(*plain, file);
  }
  return parse(text.str(), file);
}

Result<Px4Events> Px4Events::parse(const std::string& json_text, const std::string& where) {
  const json j = json::parse(json_text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("components") || !j["components"].is_object())
    return make_error(where + ": not PX4 events metadata (no \"components\" object)");
  Px4Events out;
  // Each `value(...)` kept in a name of its own: a range over a temporary's items() would outlive it.
  for (const auto& [component_key, c] : j["components"].items()) {
    const auto component_number = number_of(component_key);
    if (!component_number || *component_number > 255)
      return make_error(where + ": component \"" + component_key + "\" is not a number");
    const int component = static_cast<int>(*component_number);
    const json enums = c.value("enums", json::object());
    for (const auto& [name, e] : enums.items()) {
      Enum en{e.value("type", std::string("uint8_t")), e.value("is_bitfield", false), {}, {}};
      const json entries = e.value("entries", json::object());
      for (const auto& [value, entry] : entries.items()) {
        const std::string description = entry.value("description", std::string());
        const auto v = number_of(value);
        if (!v) return make_error(where + ": enum " + name + "'s value \"" + value + "\" is not a number");
        en.words[*v] = description.empty() ? entry.value("name", value) : description;
        en.values[entry.value("name", value)] = *v;
      }
      out.enums_[{component, name}] = std::move(en);
    }
    const json groups = c.value("event_groups", json::object());
    for (const auto& [group, g] : groups.items()) {
      const json events = g.value("events", json::object());
      for (const auto& [sub_id, e] : events.items()) {
        Event ev{e.value("message", std::string()), group, {}};
        for (const auto& a : e.value("arguments", json::array())) ev.argument_types.push_back(a.value("type", ""));
        const auto sub = number_of(sub_id);
        if (!sub || *sub > 0xffffff) return make_error(where + ": event id \"" + sub_id + "\" is not a 24-bit number");
        out.events_[(static_cast<std::uint32_t>(component) << 24) | static_cast<std::uint32_t>(*sub)] = std::move(ev);
      }
    }
  }
  if (out.events_.empty()) return make_error(where + ": PX4 events metadata without a single event");
  return out;
}

std::optional<std::uint64_t> Px4Events::mode_group(const std::string& name) const {
  for (const auto& [key, e] : enums_) {
    if (key.second != kModeGroups) continue;
    if (const auto it = e.values.find(name); it != e.values.end()) return it->second;
  }
  return std::nullopt;
}

const Px4Events::Enum* Px4Events::find_enum(const std::string& type, int component) const {
  const std::string name = unqualified(type);
  if (const auto it = enums_.find({component, name}); it != enums_.end()) return &it->second;
  for (const auto& [key, e] : enums_)
    if (key.second == name) return &e;  // an enum of the common component's
  return nullptr;
}

std::optional<std::string> Px4Events::argument(const std::string& type, std::span<const std::uint8_t> bytes,
                                               std::size_t& at, int precision, int component) const {
  const Enum* en = find_enum(type, component);
  const std::string base = en ? en->type : type;
  const std::size_t n = size_of(base);
  if (n == 0 || at + n > bytes.size()) return std::nullopt;
  std::string words;
  if (base == "float") {
    float f = 0;
    std::memcpy(&f, bytes.data() + at, sizeof f);
    words = precision >= 0 ? fmt::format("{:.{}f}", f, precision) : fmt::format("{:g}", f);
  } else {
    const auto v = integer_at(bytes, at, n, base.front() == 'i');
    words = std::to_string(v);
    if (en && en->bitfield) {
      std::string set;
      for (const auto& [bit, w] : en->words)
        if ((static_cast<std::uint64_t>(v) & bit) != 0) set += (set.empty() ? "" : ", ") + w;
      if (!set.empty()) words = set;
    } else if (en) {
      if (const auto it = en->words.find(static_cast<std::uint64_t>(v)); it != en->words.end()) words = it->second;
    }
  }
  at += n;
  return words;
}

std::optional<EventWords> Px4Events::describe(std::uint32_t id, std::span<const std::uint8_t> arguments) const {
  const auto it = events_.find(id);
  if (it == events_.end()) return std::nullopt;
  const Event& e = it->second;
  const int component = static_cast<int>(id >> 24);
  // "{N}", "{N:.P}", with a unit after ("m", "m/s", "m_v": vertical metres).
  static const std::regex placeholder(R"(\{(\d+)(?::\.(\d+))?([A-Za-z_/]*)\})");
  // Where each argument begins: each after the one before it, and one cut short leaves those after it
  // unknown too.
  std::vector<std::size_t> starts;
  for (std::size_t at = 0; starts.size() < e.argument_types.size();) {
    const std::size_t start = at;
    if (!argument(e.argument_types[starts.size()], arguments, at, -1, component)) break;
    starts.push_back(start);
  }
  std::string out;
  auto from = e.message.cbegin();
  for (std::sregex_iterator m(e.message.begin(), e.message.end(), placeholder), end; m != end; ++m) {
    out.append(from, (*m)[0].first);
    from = (*m)[0].second;
    const auto index = static_cast<std::size_t>(std::stoul((*m)[1]));
    const int precision = (*m)[2].matched ? std::stoi((*m)[2]) : -1;
    std::optional<std::string> value;
    if (index >= 1 && index <= starts.size()) {
      std::size_t at = starts[index - 1];
      value = argument(e.argument_types[index - 1], arguments, at, precision, component);
    }
    std::string unit = (*m)[3];
    if (unit == "m_v") unit = "m";
    out += value.value_or("?") + (unit.empty() ? "" : " " + unit);
  }
  out.append(from, e.message.cend());
  EventWords words{out, e.group, std::nullopt};
  if (!e.argument_types.empty() && unqualified(e.argument_types.front()) == kModeGroups && arguments.size() >= 4)
    words.modes = static_cast<std::uint64_t>(integer_at(arguments, 0, 4, false));
  return words;
}

}  // namespace cf::ual
