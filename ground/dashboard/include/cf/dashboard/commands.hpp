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

// POST /api/gimbal {"drone": "drone1", "taken": true, "pan": rad/s, "tilt": rad/s, "zoom": 1..8,
// "autofocus": bool}: posted again while held (the stick's rates; a page that stops posting lets go);
// {"drone": "drone1", "taken": false} hands it back. One director at a time holds a drone's gimbal.
struct HoldGimbal {
  std::string drone;
  bool taken = false;
  double pan = 0.0;   // rad/s, positive counter-clockwise
  double tilt = 0.0;  // rad/s, positive down
  double zoom = 1.0;
  bool autofocus = true;
};

inline constexpr double kMaxHandRate = 1.5;  // rad/s: the stick's full deflection
inline constexpr double kMaxHandZoom = 8.0;

// POST /api/take_out {"drone": "drone2"} or {"shot": "finish-side"}: the director's re-planning.
struct TakeOut {
  std::string kind;  // "drone" or "shot"
  std::string id;
};

using Command = std::variant<RaiseEvent, RaiseAlarm, HoldGimbal, TakeOut>;

struct ParsedCommand {
  std::optional<Command> command;
  int status = 200;  // 400 malformed, 404 no such command, 409 not now
  std::string error;
};

// `who`: the client asking (a gimbal held by another is refused, 409).
ParsedCommand parse_command(const std::string& path, const std::string& body, const FleetView& view,
                            const std::string& who = {});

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
