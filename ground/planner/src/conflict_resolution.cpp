#include "cf/planner/conflict_resolution.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <set>
#include <tuple>

#include "cf/planner/planner.hpp"

namespace cf::planner {
namespace {

// The go-to a drone is flying (not waiting at its end) at t, or none.
std::optional<std::size_t> moving_goto(const DronePlan& plan, double t) {
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    const PlannedAction& a = plan.actions[i];
    if (a.kind == ActionKind::GoTo && a.planned_start <= t && t <= a.planned_end) return i;
  }
  return std::nullopt;
}

bool overlaps(const PlannedConflict& c, const PlannedConflict& was) {
  return c.first == was.first && c.second == was.second && c.start <= was.end + 1.0 && c.end >= was.start - 1.0;
}

// The go-to flown level at `layer`; false when a segment is not free or the drone would reach its goal
// too late for what follows (a shot's run-up, less the arrival margin; a landing just follows later).
bool fly_goto_at(DronePlan& plan, std::size_t i, double layer, const Vec3& from, const PlannerSettings& s,
                 const TransitPlanner& transit) {
  PlannedAction& go = plan.actions[i];
  const Vec3 to = go.navigation.waypoints.back();
  std::vector<Vec3> path{from, {from.x(), from.y(), layer}};
  for (std::size_t k = 0; k + 1 < go.navigation.waypoints.size(); ++k) {
    const Vec3& w = go.navigation.waypoints[k];
    path.emplace_back(w.x(), w.y(), layer);
  }
  path.emplace_back(to.x(), to.y(), layer);
  path.push_back(to);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    if (!transit.airspace().segment_is_free(path[k], path[k + 1])) return false;
  }
  const double end = go.planned_start + leg_time(path, go.navigation.speed, s.timing_of(plan.drone_id));
  const double delay = end - go.planned_end;
  if (i + 1 < plan.actions.size()) {
    const PlannedAction& next = plan.actions[i + 1];
    if (next.kind == ActionKind::Shoot && end > next.planned_start - next.run_up - s.arrival_margin) return false;
    if (next.kind == ActionKind::Land) {
      plan.actions[i + 1].planned_start += delay;
      plan.actions[i + 1].planned_end += delay;
    }
  }
  go.navigation.waypoints.assign(path.begin() + 1, path.end());
  go.planned_end = end;
  return true;
}

}  // namespace

std::vector<ResolvedConflict> resolve_conflicts(const Mission& mission, std::vector<DronePlan>& plans,
                                                std::vector<PlannedConflict>& conflicts, const PlannerSettings& s,
                                                const TransitPlanner& transit) {
  std::vector<ResolvedConflict> out;
  std::set<std::tuple<std::string, std::string, long>> tried;
  // A change to a go-to moves the drone from the go-to's start to the end of its plan at the latest:
  // each try is checked over that window only, and the whole plan again once a change is kept.
  const auto check = [&](double from, double to) {
    ConflictRule rule = conflict_rule(s);
    rule.from = from;
    rule.to = to;
    return planned_conflicts(mission, plans, rule);
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (const PlannedConflict& c : conflicts) {
      if (!tried.insert({c.first, c.second, static_cast<long>(c.at * 10)}).second) continue;
      for (const std::string& id : {c.first, c.second}) {
        auto plan = std::find_if(plans.begin(), plans.end(), [&](const DronePlan& p) { return p.drone_id == id; });
        const auto drone =
            std::find_if(mission.drones.begin(), mission.drones.end(), [&](const DroneSpec& d) { return d.id == id; });
        const auto i = moving_goto(*plan, c.at);
        if (!i) continue;
        // Where the go-to sets off: where the plan has the drone at its start.
        const Vec3 from = *PlannedTrajectory(*plan, mission, drone->home).position(plan->actions[*i].planned_start);
        // Above both ends and the conflict by what the pair must keep (1 m more), then by twice that.
        const double base = std::max({from.z(), plan->actions[*i].navigation.waypoints.back().z(), c.where.z()});
        const double clear = std::max(s.conflict_separation, s.conflict_course_separation);
        const double window_from = plan->actions[*i].planned_start - s.conflict_horizon - 1.0;
        const auto in_window = check(window_from, std::numeric_limits<double>::infinity());
        for (const double layer : {base + clear + 1.0, base + 2.0 * clear + 1.0}) {
          if (layer > s.transit.max_altitude) break;
          const DronePlan before = *plan;
          if (!fly_goto_at(*plan, *i, layer, from, s, transit)) {
            *plan = before;
            continue;
          }
          const auto after = check(window_from, std::numeric_limits<double>::infinity());
          const bool gone =
              std::none_of(after.begin(), after.end(), [&](const PlannedConflict& n) { return overlaps(n, c); });
          if (gone && after.size() < in_window.size()) {
            out.push_back({c, id, plan->actions[*i].id, layer});
            conflicts = check(0.0, std::numeric_limits<double>::infinity());
            changed = true;
            break;
          }
          *plan = before;
        }
        if (changed) break;
      }
      if (changed) break;  // the list changed: start over on the new one
    }
  }
  return out;
}

std::string describe(const ResolvedConflict& r) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "conflict resolved in the plan: %s flies %s at %.0f m so as not to cross %s (%s) at t~%.1f s near "
                "(%.0f, %.0f, %.0f)",
                r.drone.c_str(), r.action.c_str(), r.layer,
                (r.drone == r.conflict.first ? r.conflict.second : r.conflict.first).c_str(),
                (r.drone == r.conflict.first ? r.conflict.second_action : r.conflict.first_action).c_str(),
                r.conflict.at, r.conflict.where.x(), r.conflict.where.y(), r.conflict.where.z());
  return buf;
}

}  // namespace cf::planner
