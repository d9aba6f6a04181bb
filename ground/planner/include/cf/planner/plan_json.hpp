#pragma once
// Plans as JSON, in one shape for every reader: the mission log (the report), the dashboard's page (a
// live plan, a designed mission's), `cinefleet-mission-controller --plan-only --plan-format json`.
#include <nlohmann/json.hpp>
#include <vector>

#include "cf/planner/planner.hpp"

namespace cf::planner {

// {"revision", "actions": [{"index", "id", "kind", "planned_start", "planned_end", "waypoints": [[x, y, z]],
// "start_event" (shots)}]}
nlohmann::json drone_plan_json(const DronePlan& plan);
// [{"drones": [a, b], "actions": [a's, b's], "start", "end", "at", "min_distance", "where": [x, y, z]}]
nlohmann::json conflicts_json(const std::vector<PlannedConflict>& conflicts);
// {"mission", "optimal", "expected_end", "shot_drone", "warnings", "uncovered": [{"shot", "reason"}],
// "conflicts", "plans": {drone: drone_plan_json}}
nlohmann::json mission_plan_json(const Mission& mission, const MissionPlan& plan);

}  // namespace cf::planner
