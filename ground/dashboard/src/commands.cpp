#include "cf/dashboard/commands.hpp"

#include <algorithm>

namespace cf::dashboard {
namespace {

using nlohmann::json;

ParsedCommand refuse(int status, std::string why) {
  return {std::nullopt, status, std::move(why)};
}

// A string field of the body: its value, or why it cannot be taken.
std::optional<std::string> string_field(const json& body, const char* name, bool required, std::string& why) {
  if (!body.contains(name) || body[name].is_null()) {
    if (required) why = std::string("the field '") + name + "' is missing";
    return required ? std::nullopt : std::optional<std::string>("");
  }
  if (!body[name].is_string()) {
    why = std::string("the field '") + name + "' must be a string, not " + body[name].type_name();
    return std::nullopt;
  }
  return body[name].get<std::string>();
}

std::string unknown_field(const json& body, std::initializer_list<const char*> known) {
  for (const auto& [key, value] : body.items()) {
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) return key;
  }
  return {};
}

}  // namespace

ParsedCommand parse_command(const std::string& path, const std::string& text, const FleetView& view) {
  const json body = json::parse(text, nullptr, false);
  if (body.is_discarded()) return refuse(400, "the body is not JSON");
  if (!body.is_object()) return refuse(400, std::string("the body must be a JSON object, not ") + body.type_name());
  std::string why;
  if (path == "/api/event") {
    if (auto k = unknown_field(body, {"event"}); !k.empty()) return refuse(400, "unknown field '" + k + "'");
    const auto event = string_field(body, "event", true, why);
    if (!event) return refuse(400, why);
    if (auto no = view.why_not_raisable(*event); !no.empty()) return refuse(409, no);
    return {RaiseEvent{*event}, 200, {}};
  }
  if (path == "/api/alarm") {
    if (auto k = unknown_field(body, {"drone", "message"}); !k.empty()) return refuse(400, "unknown field '" + k + "'");
    const auto drone = string_field(body, "drone", false, why);
    const auto message = drone ? string_field(body, "message", false, why) : std::nullopt;
    if (!drone || !message) return refuse(400, why);
    if (!drone->empty() && !view.has_drone(*drone)) return refuse(400, "the mission has no drone '" + *drone + "'");
    return {RaiseAlarm{*drone, message->empty() ? "the director's alarm (dashboard)" : *message}, 200, {}};
  }
  return refuse(404, "no command " + path);
}

std::string EventGate::admit(const std::string& event, const FleetView& view) {
  if (auto no = view.why_not_raisable(event); !no.empty()) return no;
  if (!requested_.insert(event).second) return event + " was requested already: it goes out once";
  return {};
}

}  // namespace cf::dashboard
