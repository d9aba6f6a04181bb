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

// A number field within [lo, hi], or `fallback` when absent.
std::optional<double> number_field(const json& body, const char* name, double lo, double hi, double fallback,
                                   std::string& why) {
  if (!body.contains(name)) return fallback;
  if (!body[name].is_number()) {
    why = std::string("the field '") + name + "' must be a number, not " + body[name].type_name();
    return std::nullopt;
  }
  const double v = body[name].get<double>();
  if (v < lo || v > hi) {
    why = std::string("the field '") + name + "' is " + body[name].dump() + ", outside [" + json(lo).dump() + ", " +
          json(hi).dump() + "]";
    return std::nullopt;
  }
  return v;
}

std::optional<bool> bool_field(const json& body, const char* name, bool fallback, std::string& why) {
  if (!body.contains(name)) return fallback;
  if (!body[name].is_boolean()) {
    why = std::string("the field '") + name + "' must be true or false, not " + body[name].type_name();
    return std::nullopt;
  }
  return body[name].get<bool>();
}

ParsedCommand parse_gimbal(const json& body, const FleetView& view, const std::string& who) {
  std::string why;
  const auto drone = string_field(body, "drone", true, why);
  if (!drone) return refuse(400, why);
  if (!view.has_drone(*drone)) return refuse(400, "the mission has no drone '" + *drone + "'");
  const auto taken = bool_field(body, "taken", true, why);
  const auto pan = number_field(body, "pan", -kMaxHandRate, kMaxHandRate, 0.0, why);
  const auto tilt = number_field(body, "tilt", -kMaxHandRate, kMaxHandRate, 0.0, why);
  const auto zoom = number_field(body, "zoom", 1.0, kMaxHandZoom, 1.0, why);
  const auto autofocus = bool_field(body, "autofocus", true, why);
  if (!taken || !pan || !tilt || !zoom || !autofocus) return refuse(400, why);
  if (const HandView* h = view.hand(*drone); h != nullptr && h->who != who)
    return refuse(409, *drone + "'s gimbal is held by " + h->who + " since t=" + json(h->since).dump() + " s");
  if (!*taken && view.hand(*drone) == nullptr) return refuse(409, *drone + "'s gimbal is not held by hand");
  return {HoldGimbal{*drone, *taken, *pan, *tilt, *zoom, *autofocus}, 200, {}};
}

std::string unknown_field(const json& body, std::initializer_list<const char*> known) {
  for (const auto& [key, value] : body.items()) {
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) return key;
  }
  return {};
}

}  // namespace

ParsedCommand parse_command(const std::string& path, const std::string& text, const FleetView& view,
                            const std::string& who) {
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
  if (path == "/api/gimbal") {
    if (auto k = unknown_field(body, {"drone", "taken", "pan", "tilt", "zoom", "autofocus"}); !k.empty())
      return refuse(400, "unknown field '" + k + "'");
    return parse_gimbal(body, view, who);
  }
  if (path == "/api/take_out") {
    if (auto k = unknown_field(body, {"drone", "shot"}); !k.empty()) return refuse(400, "unknown field '" + k + "'");
    if (body.contains("drone") == body.contains("shot")) return refuse(400, "name one 'drone' or one 'shot'");
    const char* kind = body.contains("drone") ? "drone" : "shot";
    const auto id = string_field(body, kind, true, why);
    if (!id) return refuse(400, why);
    if (auto no = view.why_not_taken_out(kind, *id); !no.empty())
      return refuse(no.rfind("the mission has no", 0) == 0 ? 400 : 409, no);
    return {TakeOut{kind, *id}, 200, {}};
  }
  return refuse(404, "no command " + path);
}

std::string EventGate::admit(const std::string& event, const FleetView& view) {
  if (auto no = view.why_not_raisable(event); !no.empty()) return no;
  if (!requested_.insert(event).second) return event + " was requested already: it goes out once";
  return {};
}

}  // namespace cf::dashboard
