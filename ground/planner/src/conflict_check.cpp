#include "cf/planner/conflict_check.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "cf/planner/planner.hpp"

namespace cf::planner {

namespace {

// s over which a shot's closing velocity is measured.
constexpr double kEndVelocityWindow = 0.2;

// A shot's velocity as it ends.
Vec3 end_velocity(const PlannedAction& shot, const Mission& mission) {
  const double d = shot.shot.duration;
  if (d <= kEndVelocityWindow) return Vec3::Zero();
  return (shot_pose(shot.shot, mission, shot.planned_start, d).position -
          shot_pose(shot.shot, mission, shot.planned_start, d - kEndVelocityWindow).position) /
         kEndVelocityWindow;
}

// How far along a path of `length` a drone is `since` s into the `span` it has for it, setting off and
// stopping at `accel` (0: at constant speed): at the cruise speed that covers it in the span, or harder
// where the span is too short at `accel` (a plan that left it too little time).
double distance_along(double since, double span, double length, double accel) {
  if (span <= 1e-9) return length;
  since = std::clamp(since, 0.0, span);
  if (accel <= 0.0) return length * since / span;
  accel = std::max(accel, 4.0 * length / (span * span));
  const double disc = std::max(0.0, span * span - 4.0 * length / accel);
  const double cruise = accel * (span - std::sqrt(disc)) / 2.0;
  const double ramp = cruise / accel;
  if (since < ramp) return 0.5 * accel * since * since;
  if (since > span - ramp) return length - 0.5 * accel * (span - since) * (span - since);
  return 0.5 * accel * ramp * ramp + cruise * (since - ramp);
}

}  // namespace

Vec3 PlannedTrajectory::run_out_at(const Segment& s, double since) {
  const double speed = s.run_velocity.norm();
  if (speed <= 0.0) return s.run_from;
  return s.run_from + s.run_velocity * since - 0.5 * s.accel * since * since * (s.run_velocity / speed);
}

PlannedTrajectory::PlannedTrajectory(const DronePlan& plan, const Mission& mission, const Vec3& home, double braking)
    : mission_(mission) {
  Vec3 at = home;
  const PlannedAction* last_shot = nullptr;  // the action before, if a shot
  for (const auto& a : plan.actions) {
    Segment s;
    s.action = &a;
    s.end = a.planned_end;
    switch (a.kind) {
      case ActionKind::TakeOff: {
        const double z = a.navigation.waypoints.empty() ? at.z() + 10.0 : a.navigation.waypoints.back().z();
        s.start = a.planned_start;
        s.path = Rail({at, Vec3(at.x(), at.y(), z)});
        break;
      }
      case ActionKind::GoTo:
        s.start = a.planned_start;
        {
          s.accel = braking;
          s.run_from = at;
          if (last_shot != nullptr && braking > 0.0) {
            // The go-to's planned time spent braking, then the rest of its path from where it stopped.
            s.run_velocity = end_velocity(*last_shot, mission);
            s.run_time = std::min(s.run_velocity.norm() / braking, a.planned_end - a.planned_start);
          }
          const Vec3 stop = run_out_at(s, s.run_time);
          std::vector<Vec3> points{stop};
          points.insert(points.end(), a.navigation.waypoints.begin(), a.navigation.waypoints.end());
          s.path = Rail(points);
          break;
        }
      case ActionKind::Land:
        s.start = a.planned_start;
        s.path = Rail({at, Vec3(at.x(), at.y(), home.z())});
        break;
      case ActionKind::Shoot:
        s.start = a.planned_start - a.run_up;
        s.shot = true;
        s.run_from = at;
        break;
    }
    segments_.push_back(s);
    last_shot = s.shot ? &a : nullptr;
    at = s.shot ? shot_pose(a.shot, mission, a.planned_start, a.shot.duration).position
                : s.path.point_at(s.path.length());
    end_ = std::max(end_, s.end);
  }
}

std::optional<Vec3> PlannedTrajectory::position(double t) const {
  if (segments_.empty() || t < segments_.front().start || t > end_) return std::nullopt;  // on the ground
  // The last segment started by t; before its start, hovering where the one before left the drone.
  const auto it = std::find_if(segments_.rbegin(), segments_.rend(), [&](const Segment& s) { return s.start <= t; });
  const Segment& s = *it;
  if (s.shot) {
    const double start = s.action->planned_start;
    const double run_up = s.action->run_up;
    if (t < start && run_up > 0.0) {
      // From where it waited onto the reference, speeding up evenly: at its start on it, at its speed
      // (the go-to's goal is half a run-up's travel behind the reference's start).
      const double u = (t - s.start) / run_up;
      return Vec3(s.run_from + (shot_pose(s.action->shot, mission_, start, 0.0).position - s.run_from) * u * u);
    }
    return shot_pose(s.action->shot, mission_, start, std::min(t, s.end) - start).position;
  }
  if (s.action->kind == ActionKind::Land && t >= s.end) return std::nullopt;
  const double since = t - s.start;
  if (since < s.run_time) return run_out_at(s, since);
  return s.path.point_at(distance_along(since - s.run_time, s.end - s.start - s.run_time, s.path.length(), s.accel));
}

std::string PlannedTrajectory::action_at(double t) const {
  std::string id;
  for (const auto& s : segments_) {
    if (s.start <= t) id = s.action->id;
  }
  return id;
}

std::vector<PlannedConflict> planned_conflicts(const Mission& mission, const std::vector<DronePlan>& plans,
                                               const ConflictRule& rule) {
  const double separation = rule.separation, step = rule.step;
  std::vector<PlannedTrajectory> tracks;
  std::vector<std::string> ids;
  double end = 0.0;
  for (const auto& d : mission.drones) {
    const auto plan = std::find_if(plans.begin(), plans.end(), [&](const DronePlan& p) { return p.drone_id == d.id; });
    if (plan == plans.end() || plan->actions.empty()) continue;
    tracks.emplace_back(*plan, mission, d.home, rule.braking);
    ids.push_back(d.id);
    end = std::max(end, tracks.back().end());
  }
  // Each track sampled once on a common grid; the pairs compare samples, and the next sample gives
  // each drone's velocity.
  const auto samples = static_cast<std::size_t>(std::min(end, rule.to) / step) + 2;
  const auto first = static_cast<std::size_t>(std::max(0.0, rule.from) / step);
  std::vector<std::vector<std::optional<Vec3>>> at(tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    at[i].resize(samples + 1);
    for (std::size_t k = first; k <= samples; ++k) at[i][k] = tracks[i].position(static_cast<double>(k) * step);
  }
  // How close the courses of two closing drones come (infinite: not closing, or no courses).
  const auto course = [&](std::size_t i, std::size_t j, std::size_t k) {
    const auto &a = at[i][k], &b = at[j][k], &a1 = at[i][k + 1], &b1 = at[j][k + 1];
    if (rule.horizon <= 0.0 || !a || !b || !a1 || !b1) return std::numeric_limits<double>::infinity();
    const ClosestApproach ca = closest_approach(*b - *a, ((*b1 - *b) - (*a1 - *a)) / step, rule.horizon);
    return ca.time > 0.0 ? ca.distance : std::numeric_limits<double>::infinity();
  };
  std::vector<PlannedConflict> out;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    for (std::size_t j = i + 1; j < tracks.size(); ++j) {
      std::optional<PlannedConflict> open;
      for (std::size_t k = first; k < samples; ++k) {
        const double t = static_cast<double>(k) * step;
        const auto& a = at[i][k];
        const auto& b = at[j][k];
        // The closest between this sample and the next, each drone moving straight between them: two
        // drones closing at 16 m/s are 3.2 m further on at each 0.2 s sample and could meet unseen.
        const auto &a1 = at[i][k + 1], &b1 = at[j][k + 1];
        const double d = !a || !b     ? std::numeric_limits<double>::infinity()
                         : !a1 || !b1 ? (*a - *b).norm()
                                      : closest_approach(*b - *a, ((*b1 - *b) - (*a1 - *a)) / step, step).distance;
        const double ahead = d < separation ? d : course(i, j, k);
        if (d < separation || ahead < rule.course_separation) {
          if (!open) {
            open = PlannedConflict{ids[i], ids[j],       "",   "", t, t, std::numeric_limits<double>::infinity(),
                                   t,      Vec3::Zero(), ahead};
          }
          open->end = t;
          open->closest_course = std::min(open->closest_course, ahead);
          open->meet = open->meet || d < separation;
          if (d <= open->min_distance) {
            open->min_distance = d;
            open->at = t;
            open->where = 0.5 * (*a + *b);
            open->first_action = tracks[i].action_at(t);
            open->second_action = tracks[j].action_at(t);
          }
        } else if (open) {
          out.push_back(*open);
          open.reset();
        }
      }
      if (open) out.push_back(*open);
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.at < y.at; });
  return out;
}

std::string describe(const PlannedConflict& c) {
  char buf[400];
  if (c.meet) {
    std::snprintf(buf, sizeof buf,
                  "planned conflict: %s (%s) and %s (%s) come within %.1f m of each other at t~%.1f s near (%.0f, "
                  "%.0f, %.0f), closer than the separation from t~%.1f to %.1f s; collision avoidance will give way "
                  "in flight",
                  c.first.c_str(), c.first_action.c_str(), c.second.c_str(), c.second_action.c_str(), c.min_distance,
                  c.at, c.where.x(), c.where.y(), c.where.z(), c.start, c.end);
  } else {
    std::snprintf(buf, sizeof buf,
                  "planned conflict: %s (%s) and %s (%s) head for each other from t~%.1f to %.1f s (their courses "
                  "come within %.1f m; the plan keeps them %.1f m apart, at t~%.1f s near (%.0f, %.0f, %.0f)); "
                  "collision avoidance will act on the courses in flight",
                  c.first.c_str(), c.first_action.c_str(), c.second.c_str(), c.second_action.c_str(), c.start, c.end,
                  c.closest_course, c.min_distance, c.at, c.where.x(), c.where.y(), c.where.z());
  }
  return buf;
}

}  // namespace cf::planner
