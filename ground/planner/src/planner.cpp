#include "cf/planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "cf/common/planning/path_planner.hpp"
#include "cf/common/planning/transit.hpp"
#include "cf/common/shots/shot_geometry.hpp"
#include "cf/common/shots/target_motion.hpp"
#include "cf/common/shots/trailer_reference.hpp"
#include "cf/planner/assignment.hpp"

namespace cf::planner {
namespace {

// The search for a shot's start (a pose that moves with its target, the leg there): at most this many
// rounds, done once the pose moves less than this. Each round shrinks the error by the target's speed
// over the drone's (a rider at 4 m/s, a drone at 8: by half).
constexpr int kStartIterations = 8;
constexpr double kStartTolerance = 0.1;  // m

// The RT of a shot as planned, for a shot expected to start at mission time `start`: the rail for
// virtual-traj; for the modes that follow a target, where the target's route and speed say it will be
// (from its start event's expected time): its projection on the rail (virtual-path) or itself.
// How long a target is expected to have been moving at mission time t (its start event at its expected
// time), or nothing for a target with neither route nor track (a real one: it goes where it goes).
std::optional<double> expected_moving_for(const TargetSpec* t, const Mission& mission, double time) {
  if (t == nullptr || !t->has_sim || (t->route.empty() && t->track.empty())) return std::nullopt;
  const EventSpec* e = t->start_event.empty() ? nullptr : mission.event(t->start_event);
  const double moving_since = e ? e->expected_at : 0.0;
  return std::max(0.0, time - moving_since);
}

struct PlannedRt {
  VirtualTrajectory rt;
  std::optional<double> heading;  // where the bar starts, if not along the RT's path
};

// The heading an actual-target RT starts with: the shot's, or the way its target is expected to move
// `since` seconds after it set off (standing still then, as it sets off with its event: the way it will go).
double starting_heading(const ShotSpec& shot, const TargetMotion* motion, std::optional<double> since) {
  if (shot.rt_heading_given || motion == nullptr || !since) return deg2rad(shot.rt_heading_deg);
  const Vec3 way = motion->velocity(*since).head<2>().norm() > 0.0
                       ? motion->velocity(*since)
                       : Vec3(motion->position(*since + 1.0) - motion->position(*since));
  return way.head<2>().norm() > 1e-6 ? std::atan2(way.y(), way.x()) : deg2rad(shot.rt_heading_deg);
}

double starting_heading(const ShotSpec& shot, const Mission& mission, double start) {
  const TargetSpec* t = shot.rt_target.empty() ? nullptr : mission.target(shot.rt_target);
  const auto since = expected_moving_for(t, mission, start);
  if (!since) return starting_heading(shot, nullptr, since);
  const TargetMotion motion(*t);
  return starting_heading(shot, &motion, since);
}

PlannedRt planned_rt(const ShotSpec& shot, const Mission& mission, double start) {
  if (shot.rt_mode == RtMode::VirtualTraj) return {VirtualTrajectory(shot), std::nullopt};
  const bool actual = shot.rt_mode == RtMode::ActualTarget;
  const TargetSpec* t = shot.rt_target.empty() ? nullptr : mission.target(shot.rt_target);
  const auto since = expected_moving_for(t, mission, start);
  const Rail rail = actual ? Rail({Vec3::Zero()}) : shot_rail(shot);
  if (!since) {
    return {VirtualTrajectory(rail, 0.0),
            actual ? std::optional(starting_heading(shot, nullptr, since)) : std::nullopt};
  }
  const TargetMotion motion(*t);
  const std::optional<double> heading =
      actual ? std::optional<double>(starting_heading(shot, &motion, since)) : std::nullopt;
  if (actual) {
    if (!motion.follows_track()) {
      // At its cruising speed from where it is expected (its setting off is not modelled: a few metres).
      return {VirtualTrajectory(motion.route(), t->speed, motion.arc_length(*since)), heading};
    }
    return {VirtualTrajectory(Rail(motion.path_from(*since)), motion.mean_speed()), heading};
  }
  return {VirtualTrajectory(rail, motion.mean_speed(), rail.project(motion.position(*since))), heading};
}

std::string describe(const Sequence& q) {
  std::string ids;
  for (const auto* s : q.shots) ids += (ids.empty() ? "" : " -> ") + s->id;
  return "sequence [" + ids + "] (starts on " + q.event + " at t~" + std::to_string(static_cast<int>(q.start)) + " s)";
}

// The moment most sequences of one event are flying (their shots' expected spans overlap): sequences
// on one event move with it together, so their overlap is certain; sequences on different events may
// still be moved apart by them.
struct Crowd {
  std::string event;
  double time = 0.0;
  std::vector<const Sequence*> sequences;
};

Crowd busiest_moment(const std::vector<Sequence>& seqs) {
  Crowd best;
  for (const auto& q : seqs) {
    Crowd c{q.event, q.start, {}};
    for (const auto& other : seqs) {
      if (other.event == q.event && other.start <= q.start && q.start < other.end) c.sequences.push_back(&other);
    }
    if (c.sequences.size() > best.sequences.size()) best = c;
  }
  return best;
}

std::string whole_seconds(double t) {
  return std::to_string(static_cast<int>(std::lround(t)));
}

// A drone reaching the start of a shot late, or with less than the margin to spare: when it is there,
// when the shot is due (its event's expected time and delay), and the earliest its event can come for
// the shot to start on time. Events are estimates: the drones wait for them.
std::string late_arrival(const std::string& drone, const ShotSpec& shot, const Mission& mission, double arrive,
                         double due, double margin) {
  const EventSpec* e = mission.event(shot.start_event);
  const double expected = e ? e->expected_at : 0.0;
  char gap[32];
  std::snprintf(gap, sizeof gap, "%.1f", std::abs(arrive - due));
  const std::string when =
      std::string(arrive > due ? "" : "only ") + gap + " s " + (arrive > due ? "after" : "before") + " it is due";
  return drone + " reaches the start of " + shot.id + " at t~" + whole_seconds(arrive) + " s, " + when + " (t~" +
         whole_seconds(due) + " s: " + shot.start_event + " expected at t~" + whole_seconds(expected) + " s + " +
         whole_seconds(due - expected) + " s); for " + shot.id + " to start on time with " + whole_seconds(margin) +
         " s to spare, " + shot.start_event + " should come at t~" +
         whole_seconds(std::ceil(expected + arrive + margin - due)) + " s or later";
}

}  // namespace

double max_reference_speed(const ShotSpec& shot, const Mission& mission, double start) {
  constexpr double kStep = 0.5;
  double fastest = 0.0;
  Vec3 prev = shot_pose(shot, mission, start, 0.0).position;
  for (double tau = kStep; tau <= shot.duration + 1e-9; tau += kStep) {
    const Vec3 p = shot_pose(shot, mission, start, tau).position;
    fastest = std::max(fastest, (p - prev).head<2>().norm() / kStep);
    prev = p;
  }
  return fastest;
}

double shot_run_up(const ShotSpec& shot, const Mission& mission, double start, bool chained,
                   const PlannerSettings& settings) {
  const double run_up =
      chained ? settings.run_up : std::min(settings.run_up, shot.start_delay + settings.lead_of(shot.start_event));
  if (run_up <= 0.0) return 0.0;
  const PlannedRt planned = planned_rt(shot, mission, start);
  RtFrame f = planned.rt.frame_at(0.0);
  if (planned.heading) f.heading = *planned.heading;
  constexpr double kStandingStill = 0.2;  // m/s
  return ShotGeometry(shot).reference(f, f, 0.0, f.origin).velocity.norm() > kStandingStill ? run_up : 0.0;
}

Pose shot_pose(const ShotSpec& shot, const Mission& mission, double start, double tau) {
  const PlannedRt planned = planned_rt(shot, mission, start);
  // As the executor flies it: the RT towing the shot's trailer from the shot's start (or its run-up).
  TowedTrajectory towed(planned.rt, trailer_length(shot), std::min(0.0, tau), planned.heading);
  RtFrame start_frame = planned.rt.frame_at(0.0);
  if (planned.heading) start_frame.heading = *planned.heading;
  const RtFrame f = towed.at(tau);
  // What the camera films: the RT (ST virtual), or where the real ST is expected then.
  Vec3 st = f.origin;
  if (shot.st_type == StType::Real) {
    const TargetSpec* t = mission.target(shot.st_target);
    if (const auto since = expected_moving_for(t, mission, start + tau)) st = TargetMotion(*t).position(*since);
  }
  const ShotReference ref = ShotGeometry(shot).reference(f, start_frame, tau, st);
  const Vec3 look = shot.st_type == StType::None ? Vec3(ref.position + 20.0 * ref.camera_direction) : st;
  return {ref.position, ref.yaw, look};
}

std::vector<Sequence> build_sequences(const Mission& mission, const PlannerSettings& settings) {
  std::map<std::string, const ShotSpec*> follower;
  for (const auto& s : mission.shots) {
    if (!s.after.empty()) follower[s.after] = &s;
  }
  std::vector<Sequence> out;
  for (const auto& s : mission.shots) {
    if (s.start_event.empty()) continue;
    Sequence q;
    q.event = s.start_event;
    const EventSpec* e = mission.event(s.start_event);
    q.start = (e ? e->expected_at : 0.0) + s.start_delay;
    double t = q.start;
    const ShotSpec* cur = &s;
    const ShotSpec* prev = nullptr;
    while (cur) {
      if (prev) {
        const double run_up = shot_run_up(*cur, mission, t, true, settings);
        const Vec3 from = shot_pose(*prev, mission, q.shot_starts.back(), prev->duration).position;
        const double gap = (shot_pose(*cur, mission, t, -run_up / 2).position - from).norm();
        if (gap > settings.reposition_threshold) t += gap / (5.0 * settings.cruise_fraction);
        t += run_up;
      }
      q.shot_starts.push_back(t);
      q.shots.push_back(cur);
      if (!cur->drone.empty()) q.pin = cur->drone;
      t += cur->duration;
      prev = cur;
      const auto it = follower.find(cur->id);
      cur = it == follower.end() ? nullptr : it->second;
    }
    q.end = t;
    out.push_back(q);
  }
  std::stable_sort(out.begin(), out.end(), [](const Sequence& a, const Sequence& b) { return a.start < b.start; });
  return out;
}

PlanningInput planning_input(const Mission& mission, const PlannerSettings& settings) {
  PlanningInput in;
  in.sequences = build_sequences(mission, settings);
  for (const auto& q : in.sequences) {
    const double run_up = shot_run_up(*q.shots.front(), mission, q.shot_starts.front(), false, settings);
    in.start_pose.push_back(shot_pose(*q.shots.front(), mission, q.shot_starts.front(), -run_up / 2));
    in.end_pose.push_back(shot_pose(*q.shots.back(), mission, q.shot_starts.back(), q.shots.back()->duration));
  }
  return in;
}

double leg_time(const LegSegments& segments, double speed, const VehicleTiming& timing) {
  const double corners = static_cast<double>(segments.size() > 1 ? segments.size() - 1 : 0);
  double t = kCornerTime * corners;
  double length = 0.0;
  for (const auto& [segment_length, height] : segments) {
    t += std::max(segment_length / speed, height / timing.climb_rate);
    length += segment_length;
  }
  return t + start_stop_time(length, speed, timing.acceleration) + timing.arrival_delay;
}

double leg_time(const std::vector<Vec3>& path, double speed, const VehicleTiming& timing) {
  LegSegments segments;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec3 d = path[i] - path[i - 1];
    segments.emplace_back(d.norm(), std::abs(d.z()));
  }
  return leg_time(segments, speed, timing);
}

std::vector<DroneStart> default_starts(const Mission& mission) {
  std::vector<DroneStart> out;
  for (const auto& d : mission.drones) out.push_back({d.home, 0.0, false, d.battery});
  return out;
}

Result<MissionPlan> plan_mission(const Mission& mission, const PlannerSettings& settings, std::uint32_t revision,
                                 const std::vector<DroneStart>& given_starts) {
  const std::vector<DroneStart> starts = given_starts.empty() ? default_starts(mission) : given_starts;
  if (starts.size() != mission.drones.size()) return make_error("planner: one start per drone expected");
  const PlanningInput input = planning_input(mission, settings);
  const auto& seqs = input.sequences;
  if (!settings.allow_partial) {
    // More sequences flying at once than drones can never all be covered: say so plainly.
    if (const auto crowd = busiest_moment(seqs); crowd.sequences.size() > mission.drones.size()) {
      std::string which;
      for (const auto* q : crowd.sequences) which += "\n  " + describe(*q);
      return make_error("cannot cover the mission: " + std::to_string(crowd.sequences.size()) + " shot sequences on " +
                        crowd.event + " fly at once at t~" + std::to_string(static_cast<int>(crowd.time)) +
                        " s but there are only " + std::to_string(mission.drones.size()) + " drones:" + which);
    }
  }
  const AssignmentProblem problem(mission, settings, seqs, input.start_pose, input.end_pose, starts);
  MissionPlan out;
  std::size_t visited = 0;
  out.assignment = problem.solve(settings.exhaustive_limit, out.score, visited);
  out.optimal = visited <= settings.exhaustive_limit;
  int total_shots = 0;
  for (const auto& q : seqs) total_shots += static_cast<int>(q.shots.size());
  std::string why;
  for (std::size_t i = 0; i < seqs.size(); ++i) {
    if (out.assignment[i] >= 0) continue;
    const std::string reason = problem.why_not(out.assignment, i);
    for (const auto* shot : seqs[i].shots) out.uncovered.push_back({shot->id, reason});
    why += "\n  " + describe(seqs[i]) + ": " + reason;
  }
  if (!seqs.empty() && (out.score.covered_shots == 0 || (!settings.allow_partial && !out.uncovered.empty()))) {
    return make_error("cannot cover the mission: " + std::to_string(out.score.covered_shots) + " of " +
                      std::to_string(total_shots) + " shots can be flown; not covered:" + why);
  }

  const LocalFrame frame(mission.origin);
  const TransitPlanner transit(mission.map, PathPlannerSettings{settings.zone_margin}, settings.transit);
  std::string leg_error;
  for (std::size_t di = 0; di < mission.drones.size(); ++di) {
    const DroneSpec& d = mission.drones[di];
    std::vector<std::size_t> flies;
    for (std::size_t i = 0; i < seqs.size(); ++i) {
      if (out.assignment[i] == static_cast<int>(di)) flies.push_back(i);
    }
    DronePlan plan;
    plan.drone_id = d.id;
    plan.mission_id = mission.id;
    plan.revision = revision;
    plan.origin = mission.origin;
    plan.safety.landing_sites.push_back(d.home);
    for (const auto& site : mission.map.landing_sites) plan.safety.landing_sites.push_back(site.position);
    plan.safety.no_fly_zones = mission.map.no_fly_zones;
    plan.safety.geofence = mission.map.geofence;
    plan.safety.endurance = d.endurance;
    plan.safety.cruise_speed = d.max_speed * settings.cruise_fraction;
    plan.safety.margin = settings.zone_margin;
    const DroneStart& from = starts[di];
    if (flies.empty() && !from.airborne) {
      out.plans.push_back(plan);
      continue;
    }
    const double v = d.max_speed * settings.cruise_fraction;
    const VehicleTiming& timing = settings.timing_of(d.id);
    auto add = [&](ActionKind kind, std::string id, std::vector<Vec3> wps, std::optional<double> yaw, double start,
                   double end, const std::optional<Vec3>& look_at = std::nullopt) {
      PlannedAction a;
      a.index = static_cast<std::uint32_t>(plan.actions.size());
      a.id = std::move(id);
      a.kind = kind;
      a.navigation.waypoints = std::move(wps);
      a.navigation.speed = v;
      a.navigation.yaw = yaw;
      a.navigation.look_at = look_at;
      a.planned_start = start;
      a.planned_end = end;
      plan.actions.push_back(a);
      return &plan.actions.back();
    };
    const Vec3 above_home = d.home + Vec3(0, 0, settings.takeoff_altitude);
    double t = from.time;
    Vec3 at = from.position;
    if (!from.airborne) {  // an airborne drone's new actions follow the one it is flying
      t += takeoff_time(timing, settings.takeoff_altitude);
      add(ActionKind::TakeOff, "take-off", {above_home}, std::nullopt, from.time, t);
      at = above_home;
    }
    for (const std::size_t qi : flies) {
      const Sequence& q = seqs[qi];
      for (std::size_t k = 0; k < q.shots.size(); ++k) {
        const ShotSpec& shot = *q.shots[k];
        // A chained shot starts when the drone is ready, so it always has time for its run-up; one started
        // by an event only within its delay. Where the shot begins depends on when the drone gets there
        // (a target goes on meanwhile), so its start is found as a fixed point: the pose at a start time,
        // the leg to it, the start that leg gives, again until the start holds.
        double starts_at = std::max(t, q.shot_starts[k]);
        double run_up = 0.0;
        Pose start;
        std::optional<std::vector<Vec3>> path;
        double leg = 0.0;
        for (int iteration = 0; iteration < kStartIterations; ++iteration) {
          run_up = shot_run_up(shot, mission, starts_at, k > 0, settings);
          const Pose pose = shot_pose(shot, mission, starts_at, -run_up / 2);
          const bool moved = iteration > 0 && (pose.position - start.position).norm() > kStartTolerance;
          start = pose;
          if (iteration > 0 && !moved) break;
          path.reset();
          leg = 0.0;
          if (k == 0 || (start.position - at).norm() > settings.reposition_threshold) {
            auto planned = transit.plan(at, start.position, {v, timing.climb_rate});
            if (!planned) {
              leg_error = d.id + " cannot reach the start of " + shot.id + ": " + planned.error().message;
              break;
            }
            leg = leg_time(*planned, v, timing);
            path = std::move(*planned);
          }
          starts_at = k == 0 ? std::max(t + leg + run_up, q.start) : t + leg + run_up;
        }
        if (!leg_error.empty()) break;
        if (path) {
          add(ActionKind::GoTo, "go-to-" + shot.id, std::vector<Vec3>(path->begin() + 1, path->end()), start.yaw, t,
              t + leg, start.look_at);
          t += leg;
        }
        if (k == 0 && t + settings.arrival_margin > q.start - run_up) {
          out.warnings.push_back(late_arrival(d.id, shot, mission, t, q.start - run_up, settings.arrival_margin));
        }
        t = k == 0 ? std::max(t + run_up, q.start) : t + run_up;
        PlannedAction* a = add(ActionKind::Shoot, shot.id, {}, std::nullopt, t, t + shot.duration);
        a->shot = shot;
        a->run_up = run_up;
        if (shot.rt_mode == RtMode::ActualTarget) a->shot.rt_heading_deg = rad2deg(starting_heading(shot, mission, t));
        if (const TargetSpec* st = mission.target(shot.st_target)) a->shot.st_source = st->source;
        if (k > 0) a->shot.start_event.clear();  // chained: starts when the previous one ends
        a->shot.after.clear();
        const double fastest = max_reference_speed(shot, mission, t);
        if (fastest > d.max_speed) {
          out.warnings.push_back("shot " + shot.id + " needs up to " + std::to_string(fastest).substr(0, 4) +
                                 " m/s but " + d.id + " flies at most " + std::to_string(d.max_speed).substr(0, 4) +
                                 " m/s: it will lag its reference");
        }
        t += shot.duration;
        at = shot_pose(shot, mission, t - shot.duration, shot.duration).position;
        out.shot_drone[shot.id] = d.id;
      }
    }
    if (!leg_error.empty()) return make_error("cannot cover the mission: " + leg_error);
    const Vec3 home_high(d.home.x(), d.home.y(), std::max(at.z(), above_home.z()));
    const auto home_path = transit.plan(at, home_high, {v, timing.climb_rate});
    if (!home_path)
      return make_error("cannot cover the mission: " + d.id + " cannot fly home: " + home_path.error().message);
    const double leg = leg_time(*home_path, v, timing);
    add(ActionKind::GoTo, "go-to-home", std::vector<Vec3>(home_path->begin() + 1, home_path->end()), std::nullopt, t,
        t + leg);
    t += leg;
    const double land = landing_time(timing, home_high.z() - d.home.z());
    add(ActionKind::Land, "land", {}, std::nullopt, t, t + land);
    out.expected_end = std::max(out.expected_end, t + land);
    out.plans.push_back(plan);
  }
  if (settings.conflict_separation > 0.0)
    out.conflicts = planned_conflicts(mission, out.plans, conflict_rule(settings));
  if (settings.resolve_conflicts && !out.conflicts.empty()) {
    out.resolved = resolve_conflicts(mission, out.plans, out.conflicts, settings, transit);
    for (const auto& p : out.plans) {
      if (!p.actions.empty()) out.expected_end = std::max(out.expected_end, p.actions.back().planned_end);
    }
  }
  for (const auto& r : out.resolved) out.warnings.push_back(describe(r));
  for (const auto& c : out.conflicts) out.warnings.push_back(describe(c));
  return out;
}

std::string summary(const Mission& mission, const MissionPlan& plan) {
  std::string out = "mission " + mission.id + ": " + std::to_string(plan.shot_drone.size()) + " of " +
                    std::to_string(mission.shots.size()) + " shots planned" +
                    (plan.optimal ? "" : " (search stopped at its node limit: best plan found)") +
                    ", last landing at t~" + std::to_string(static_cast<int>(plan.expected_end)) + " s\n";
  char line[200];
  for (const auto& p : plan.plans) {
    out += p.drone_id + ":\n";
    for (const auto& a : p.actions) {
      std::snprintf(line, sizeof line, "  %6.1f - %6.1f  %-9s %s\n", a.planned_start, a.planned_end, to_string(a.kind),
                    a.id.c_str());
      out += line;
    }
  }
  for (const auto& u : plan.uncovered) out += "not covered: " + u.shot_id + ": " + u.reason + "\n";
  out += std::to_string(plan.conflicts.size()) + " planned conflict(s), " + std::to_string(plan.warnings.size()) +
         " warning(s)\n";
  for (const auto& w : plan.warnings) out += "warning: " + w + "\n";
  return out;
}

}  // namespace cf::planner
