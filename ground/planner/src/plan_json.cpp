#include "cf/planner/plan_json.hpp"

namespace cf::planner {
namespace {

nlohmann::json xyz(const Vec3& p) {
  return {p.x(), p.y(), p.z()};
}

}  // namespace

nlohmann::json drone_plan_json(const DronePlan& plan) {
  nlohmann::json actions = nlohmann::json::array();
  for (const auto& a : plan.actions) {
    nlohmann::json waypoints = nlohmann::json::array();
    for (const auto& w : a.navigation.waypoints) waypoints.push_back(xyz(w));
    nlohmann::json j = {{"index", a.index},
                        {"id", a.id},
                        {"kind", to_string(a.kind)},
                        {"planned_start", a.planned_start},
                        {"planned_end", a.planned_end},
                        {"waypoints", waypoints}};
    if (a.kind == ActionKind::Shoot) j["start_event"] = a.shot.start_event;
    actions.push_back(std::move(j));
  }
  return {{"revision", plan.revision}, {"actions", actions}};
}

nlohmann::json conflicts_json(const std::vector<PlannedConflict>& conflicts) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& c : conflicts) {
    out.push_back({{"drones", {c.first, c.second}},
                   {"actions", {c.first_action, c.second_action}},
                   {"start", c.start},
                   {"end", c.end},
                   {"at", c.at},
                   {"min_distance", c.min_distance},
                   {"where", xyz(c.where)}});
  }
  return out;
}

nlohmann::json mission_plan_json(const Mission& mission, const MissionPlan& plan) {
  nlohmann::json uncovered = nlohmann::json::array();
  for (const auto& u : plan.uncovered) uncovered.push_back({{"shot", u.shot_id}, {"reason", u.reason}});
  nlohmann::json plans = nlohmann::json::object();
  for (const auto& p : plan.plans) plans[p.drone_id] = drone_plan_json(p);
  return {{"mission", mission.id},
          {"optimal", plan.optimal},
          {"expected_end", plan.expected_end},
          {"shot_drone", plan.shot_drone},
          {"warnings", plan.warnings},
          {"uncovered", uncovered},
          {"conflicts", conflicts_json(plan.conflicts)},
          {"plans", plans}};
}

}  // namespace cf::planner
