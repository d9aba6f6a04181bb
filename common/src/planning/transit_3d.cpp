#include "cf/common/planning/transit_3d.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <limits>

namespace cf {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Vec3 to_vec(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1], r->values[2]};
}

// A motion is valid when the straight segment keeps the margin (one FCL sweep of the segment, not
// samples along it).
class SegmentValidator final : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const AirspaceMap& airspace)
      : ob::MotionValidator(si), airspace_(airspace) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return airspace_.segment_is_free(to_vec(a), to_vec(b));
  }
  // The last valid state along the segment, by halving (planners that extend toward a sample use it).
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(a, b)) return true;
    const Vec3 pa = to_vec(a), pb = to_vec(b);
    double good = 0.0, bad = 1.0;
    for (int i = 0; i < 12; ++i) {
      const double mid = 0.5 * (good + bad);
      (airspace_.segment_is_free(pa, pa + mid * (pb - pa)) ? good : bad) = mid;
    }
    if (last.first != nullptr) si_->getStateSpace()->interpolate(a, b, good, last.first);
    last.second = good;
    return false;
  }

 private:
  const AirspaceMap& airspace_;
};

// The box a transit may use: the geofence's (or the ends' and zones', widened), and the band.
ob::RealVectorBounds search_box(const MapSpec& map, const Vec3& from, const Vec3& to, const Transit3dSettings& s) {
  Vec2 lo = from.head<2>().cwiseMin(to.head<2>()), hi = from.head<2>().cwiseMax(to.head<2>());
  if (!map.geofence.empty()) {
    lo = hi = map.geofence.front().head<2>();
    for (const auto& p : map.geofence) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
  } else {
    for (const auto& z : map.no_fly_zones) {
      for (const auto& p : z.polygon) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
    }
    lo -= Vec2::Constant(s.bounds_margin);
    hi += Vec2::Constant(s.bounds_margin);
  }
  ob::RealVectorBounds b(3);
  b.setLow(0, lo.x());
  b.setHigh(0, hi.x());
  b.setLow(1, lo.y());
  b.setHigh(1, hi.y());
  b.setLow(2, s.min_altitude);
  b.setHigh(2, s.max_altitude);
  return b;
}

}  // namespace

Result<std::vector<Vec3>> plan_transit_3d(const AirspaceMap& airspace, const MapSpec& map, const Vec3& from,
                                          const Vec3& to, const Transit3dSettings& settings) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  for (const auto& [end, name] : {std::pair{from, "start"}, std::pair{to, "goal"}}) {
    if (!airspace.point_is_free(end)) return make_error("the transit's " + std::string(name) + " is not free");
    if (end.z() < settings.min_altitude - 1e-9 || end.z() > settings.max_altitude + 1e-9)
      return make_error("the transit's " + std::string(name) + " is outside the altitude band");
  }
  if (airspace.segment_is_free(from, to)) return std::vector<Vec3>{from, to};
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  space->setBounds(search_box(map, from, to, settings));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&airspace](const ob::State* s) { return airspace.point_is_free(to_vec(s)); });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, airspace));
  si->setup();
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int i = 0; i < 3; ++i) {
    start[i] = from[i];
    goal[i] = to[i];
  }
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start, goal);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  // Any path satisfies an infinite threshold: RRT* then stops at its first one.
  if (settings.first_solution) objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  problem->setOptimizationObjective(objective);
  auto planner = std::make_shared<og::RRTstar>(si);
  planner->setProblemDefinition(problem);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(settings.time_limit));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    return make_error("no free 3-D path found in " + std::to_string(settings.time_limit) + " s");
  }
  auto* path = problem->getSolutionPath()->as<og::PathGeometric>();
  og::PathSimplifier(si).simplifyMax(*path);
  std::vector<Vec3> out;
  for (unsigned i = 0; i < static_cast<unsigned>(path->getStateCount()); ++i) out.push_back(to_vec(path->getState(i)));
  out.front() = from;
  out.back() = to;
  for (std::size_t i = 0; i + 1 < out.size(); ++i) {
    if (!airspace.segment_is_free(out[i], out[i + 1])) return make_error("the smoothed 3-D path is not free");
  }
  return out;
}

}  // namespace cf
