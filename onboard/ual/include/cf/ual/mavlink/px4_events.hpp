#pragma once
// PX4's events in words. PX4 says most of its notices (its arming checks' failures among them) as MAVLink
// EVENT messages: an id and up to 40 bytes of packed arguments, no text. The words are in the firmware's
// events metadata (all_events.json, xz-compressed as PX4's build and ROMFS ship it: etc/extras/), read
// here: each event's message template ("Battery {3} missing", "{1:.1m}"), its arguments' types and the
// enums they name (a bitfield's set bits each by its description).
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cf/common/result.hpp"

namespace cf::ual {

// An event told: its words, and the group the metadata files it under ("arming_check": why it will not
// arm; "health", "default", ...).
struct EventWords {
  std::string text;
  std::string group;
  // The navigation modes it is about, where its first argument says (an arming check's: a check that
  // fails for offboard alone does not keep the drone from taking off).
  std::optional<std::uint64_t> modes;
};

class Px4Events {
 public:
  // From the metadata file (.json, or .json.xz); an error names the file and what is wrong.
  static Result<Px4Events> load(const std::string& file);
  // From the metadata's JSON text; `where` names it in an error.
  static Result<Px4Events> parse(const std::string& json_text, const std::string& where);

  // The event's words with its arguments filled in (the EVENT's id: component << 24 | the event's own);
  // nullopt for an id the metadata does not have.
  [[nodiscard]] std::optional<EventWords> describe(std::uint32_t id, std::span<const std::uint8_t> arguments) const;
  [[nodiscard]] std::size_t size() const { return events_.size(); }
  // The bit of PX4's navigation mode group of this name ("takeoff"), if the metadata has it.
  [[nodiscard]] std::optional<std::uint64_t> mode_group(const std::string& name) const;

 private:
  struct Enum {
    std::string type;  // its underlying integer type
    bool bitfield = false;
    std::map<std::uint64_t, std::string> words;  // value (a bit, for a bitfield) -> its description
    std::map<std::string, std::uint64_t> values;  // its entries' names
  };
  struct Event {
    std::string message;
    std::string group;
    std::vector<std::string> argument_types;
  };
  // An argument's value in words, from its bytes at `at` (moved past them); nullopt past the end.
  std::optional<std::string> argument(const std::string& type, std::span<const std::uint8_t> bytes, std::size_t& at,
                                      int precision, int component) const;
  [[nodiscard]] const Enum* find_enum(const std::string& type, int component) const;

  std::map<std::uint32_t, Event> events_;
  std::map<std::pair<int, std::string>, Enum> enums_;  // (component, name)
};

}  // namespace cf::ual
