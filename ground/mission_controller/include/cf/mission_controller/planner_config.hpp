#pragma once
#include "cf/common/config.hpp"
#include "cf/planner/planner.hpp"

namespace cf::mission_controller {

// The planner's settings from the `planner.*` keys of the controller's configuration.
inline planner::PlannerSettings planner_settings(ConfigReader& r) {
  planner::PlannerSettings s;
  s.takeoff_altitude = r.get<double>("planner.takeoff_altitude");
  // The timing of a drone whose vehicle layer announces none (its own figures replace these).
  s.timing.climb_rate = r.get<double>("planner.climb_rate");
  s.timing.acceleration = r.get<double>("planner.acceleration");
  s.timing.landing_speed = r.get<double>("planner.landing_speed");
  s.timing.landing_speed_low = s.timing.landing_speed;
  s.cruise_fraction = r.get<double>("planner.cruise_fraction");
  s.battery_reserve = r.get<double>("planner.battery_reserve");
  s.reposition_threshold = r.get<double>("planner.reposition_threshold");
  s.arrival_margin = r.get<double>("planner.arrival_margin");
  s.late_start_limit = r.get<double>("planner.late_start_limit");
  s.run_up = r.get<double>("planner.run_up");
  s.zone_margin = r.get<double>("planner.zone_margin");
  s.transit.min_altitude = r.get<double>("planner.transit_floor");
  s.transit.max_altitude = r.get<double>("planner.transit_ceiling");
  s.transit.time_limit = r.get<double>("planner.transit_search_time");
  s.allow_partial = r.get<bool>("planner.allow_partial");
  s.conflict_separation = r.get<double>("planner.conflict_separation");
  s.conflict_horizon = r.get<double>("planner.conflict_horizon");
  s.conflict_course_separation = r.get<double>("planner.conflict_course_separation");
  s.resolve_conflicts = r.get<bool>("planner.resolve_conflicts");
  s.exhaustive_limit = static_cast<std::size_t>(r.get<int>("planner.search_nodes"));
  return s;
}

}  // namespace cf::mission_controller
