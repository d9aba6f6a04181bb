#pragma once
// The director's commands as the page posts them (JSON bodies), checked before anything is sent: a body
// that is not JSON, a missing or mistyped field, an unknown drone or an event that cannot be raised now is
// refused with the status and why, and nothing changes.
#include <optional>
#include <set>
#include <string>
#include <variant>

#include "cf/dashboard/fleet_view.hpp"

namespace cf::dashboard {

struct RaiseEvent {  // POST /api/event {"event": "START_RACE"}
  std::string event;
};

struct RaiseAlarm {  // POST /api/alarm {"drone": "drone1" | null (every drone), "message": "..."}
  std::string drone;
  std::string message;
};

using Command = std::variant<RaiseEvent, RaiseAlarm>;

struct ParsedCommand {
  std::optional<Command> command;
  int status = 200;  // 400 malformed, 404 no such command, 409 not now
  std::string error;
};

ParsedCommand parse_command(const std::string& path, const std::string& body, const FleetView& view);

// An event goes out once: a second press before the mission controller's event comes back, or after, is
// refused (409), as a raised event is.
class EventGate {
 public:
  // Empty when `event` may be requested now (and remembers it), else why not.
  std::string admit(const std::string& event, const FleetView& view);

 private:
  std::set<std::string> requested_;
};

}  // namespace cf::dashboard
