#pragma once
// The director's edits of a mission file in the page, made in its text: only the numbers edited change
// (found by the positions yaml-cpp gives each node), so the file keeps its comments, order and layout.
// A shot's duration and its start's delay (added when it has none and starts on an event), and a point
// of a shot's rail (rt.path) moved on the map. The result is checked by the caller like any mission.
#include <optional>
#include <string>
#include <vector>

#include "cf/common/result.hpp"

namespace cf::dashboard {

struct MissionTextEdit {
  std::string shot;
  std::optional<double> duration;  // s
  std::optional<double> delay;     // s after its start event
  std::optional<std::size_t> rail_point;
  double x = 0.0, y = 0.0;  // the rail point's new place, ENU m
};

// The text with the edits made, or why one cannot be (names the shot and the field).
Result<std::string> edit_mission_text(const std::string& text, const std::vector<MissionTextEdit>& edits);

// A number as the file would have it: up to 3 decimals, no trailing zeros ("12.5", "20", "-3.25").
std::string yaml_number(double v);

}  // namespace cf::dashboard
