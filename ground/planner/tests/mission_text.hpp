#pragma once
// Small missions written as text, for the planner's tests.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cf/common/mission/mission_loader.hpp"
#include "cf/common/mission/plan.hpp"

namespace cf::planner::fixtures {

inline Mission load(const std::string& text) {
  auto m = load_mission_text(text, "test.yaml");
  if (!m.mission) {
    for (const auto& d : m.diagnostics) ADD_FAILURE() << d.str();
  }
  return *m.mission;
}

inline std::string mission_text(const std::string& drones, const std::string& events, const std::string& shots) {
  return "cinefleet: 1\nmission: {id: t}\norigin: {lat: 54.17, lon: 10.13, alt: 0}\ndrones:\n" + drones + "events:\n" +
         events + "shots:\n" + shots;
}

inline std::string lateral(const std::string& id, const std::string& start, double x0, const std::string& extra = "") {
  return "  - {id: " + id + ", type: lateral, start: " + start +
         ", duration: 10, rt: {mode: virtual-traj, path: [{x: " + std::to_string(x0) +
         ", y: 0}, {x: " + std::to_string(x0 + 30) +
         ", y: 0}], speed: 3}, st: {type: virtual}, params: {y_0: -10, z_0: 5}" + extra + "}\n";
}

inline const std::string kTwoDrones = "  - {id: d1, home: {x: 0, y: -20}}\n  - {id: d2, home: {x: 5, y: -20}}\n";

// The warnings that are not about conflicts between drones (those have tests of their own): late
// arrivals, speeds a drone cannot fly.
inline std::vector<std::string> non_conflict_warnings(const std::vector<std::string>& warnings) {
  std::vector<std::string> out;
  for (const auto& w : warnings) {
    if (w.rfind("planned conflict: ", 0) != 0 && w.rfind("conflict resolved in the plan: ", 0) != 0) out.push_back(w);
  }
  return out;
}

inline std::vector<ActionKind> kinds(const DronePlan& p) {
  std::vector<ActionKind> out;
  for (const auto& a : p.actions) out.push_back(a.kind);
  return out;
}

}  // namespace cf::planner::fixtures
