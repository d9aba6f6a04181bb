#pragma once
// Conflicts resolved at plan time, so that avoidance does not have to: a drone whose go-to crosses
// another drone's way flies that go-to in an altitude layer above both (up from where it sets off,
// level, then down onto its goal), when its wait at the goal leaves the time and the airspace lets it
// through. A conflict is resolved when the pair has none left about that time and the plan has no
// more conflicts than before; the others stay in the plan's conflicts and are left to avoidance.
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/mission/plan.hpp"
#include "cf/common/planning/transit.hpp"
#include "cf/planner/conflict_check.hpp"

namespace cf::planner {

struct PlannerSettings;

struct ResolvedConflict {
  PlannedConflict conflict;  // as it was
  std::string drone;         // who flies higher
  std::string action;        // its go-to
  double layer = 0.0;        // m: the go-to's level part
};

// Changes `plans` in place; returns what it resolved. `conflicts` are the plan's, and become what is left.
std::vector<ResolvedConflict> resolve_conflicts(const Mission& mission, std::vector<DronePlan>& plans,
                                                std::vector<PlannedConflict>& conflicts,
                                                const PlannerSettings& settings, const TransitPlanner& transit);

std::string describe(const ResolvedConflict& r);

}  // namespace cf::planner
