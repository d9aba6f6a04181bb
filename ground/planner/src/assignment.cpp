#include "cf/planner/assignment.hpp"

#include <algorithm>
#include <cmath>

#include "cf/common/planning/transit.hpp"
#include "cf/planner/planner.hpp"

namespace cf::planner {
namespace {

// A go-to path around the no-fly zones (no segments: there is none): each segment's length and height,
// so that the search, which asks for a leg's time at each drone's speed many times, computes no norms.
struct Leg {
  LegSegments segments;
  [[nodiscard]] bool exists() const { return !segments.empty(); }
  [[nodiscard]] double time(double speed, const VehicleTiming& timing) const {
    if (segments.empty()) return std::numeric_limits<double>::infinity();
    return leg_time(segments, speed, timing);
  }
};

// Between 2-D and 3-D paths, a leg that any drone may fly is chosen at the slowest drone's speed.
Leg leg(const TransitPlanner& transit, const Vec3& a, const Vec3& b, const TransitSpeeds& speeds) {
  const auto path = transit.plan(a, b, speeds);
  Leg out;
  if (!path) return out;
  for (std::size_t i = 1; i < path->size(); ++i) {
    const Vec3 d = (*path)[i] - (*path)[i - 1];
    out.segments.emplace_back(d.norm(), std::abs(d.z()));
  }
  if (out.segments.empty()) out.segments.emplace_back(0.0, 0.0);
  return out;
}

struct DroneSlot {
  double free_at = 0.0;  // mission time its last sequence ends
  int last = -1;         // its last sequence (-1: still at home, on the ground)
  double flight_time = 0.0;
};

}  // namespace

bool AssignmentScore::better_than(const AssignmentScore& o) const {
  if (covered_shots != o.covered_shots) return covered_shots > o.covered_shots;
  if (late != o.late) return late < o.late;
  return flight_time < o.flight_time - 1e-9;
}

struct AssignmentProblem::Impl {
  const Mission& mission;
  const PlannerSettings& s;
  const std::vector<Sequence>& seqs;
  std::vector<DroneStart> starts;
  std::vector<std::vector<Leg>> home_to_start;  // [drone][sequence]
  std::vector<std::vector<Leg>> end_to_start;   // [sequence][sequence]
  std::vector<std::vector<Leg>> end_to_home;    // [sequence][drone]
  std::vector<int> shots_from;                  // shots in sequences i.. (for the bound)

  double speed(std::size_t d) const { return mission.drones[d].max_speed * s.cruise_fraction; }
  const VehicleTiming& timing(std::size_t d) const { return s.timing_of(mission.drones[d].id); }
  double takeoff_time(std::size_t d) const { return cf::takeoff_time(timing(d), s.takeoff_altitude); }
  // The reserve is a share of a full battery, kept whatever the charge at the start.
  double budget(std::size_t d) const {
    return mission.drones[d].endurance * std::max(0.0, starts[d].battery - s.battery_reserve);
  }
  // When the drone can set off towards its first sequence.
  double first_leave(std::size_t d) const { return starts[d].time + (starts[d].airborne ? 0.0 : takeoff_time(d)); }
  double with_return(const DroneSlot& slot, std::size_t d) const {
    if (slot.last < 0) return 0.0;
    return slot.flight_time + end_to_home[static_cast<std::size_t>(slot.last)][d].time(speed(d), timing(d)) +
           landing_time(timing(d), s.takeoff_altitude);
  }

  // Sequence i on drone d: empty on success (slot updated, `late` set), else why not.
  std::string place(std::size_t i, std::size_t d, DroneSlot& slot, bool& late) const {
    const Sequence& q = seqs[i];
    const std::string& id = mission.drones[d].id;
    if (!q.pin.empty() && q.pin != id) return "pinned to " + q.pin;
    if (slot.last >= 0 && q.start < slot.free_at) {
      return "busy until t=" + std::to_string(static_cast<int>(slot.free_at)) + " s";
    }
    const bool airborne = slot.last >= 0;
    const double leave = airborne ? slot.free_at : first_leave(d);
    const Leg& l = airborne ? end_to_start[static_cast<std::size_t>(slot.last)][i] : home_to_start[d][i];
    if (!l.exists()) return "no path around the no-fly zones to its start";
    const double travel = l.time(speed(d), timing(d));
    const double arrive = leave + travel;
    if (arrive > q.start + s.start_tolerance + s.late_start_limit + 1e-9) {
      return "reaches its start at t~" + std::to_string(static_cast<int>(std::ceil(arrive))) + " s, " +
             std::to_string(static_cast<int>(std::ceil(arrive - q.start))) + " s after it is due (t~" +
             std::to_string(static_cast<int>(q.start)) + " s), later than planner.late_start_limit (" +
             std::to_string(static_cast<int>(s.late_start_limit)) + " s)";
    }
    DroneSlot next = slot;
    const double climb = airborne || starts[d].airborne ? 0.0 : takeoff_time(d);
    next.flight_time += climb + travel + std::max(0.0, q.start - arrive) + (q.end - q.start);
    next.free_at = q.end + std::max(0.0, arrive - q.start);  // a late start ends late
    next.last = static_cast<int>(i);
    if (with_return(next, d) > budget(d)) {
      return "needs " + std::to_string(static_cast<int>(with_return(next, d))) + " s of flight, battery allows " +
             std::to_string(static_cast<int>(budget(d))) + " s";
    }
    late = arrive + s.arrival_margin > q.start;
    slot = next;
    return {};
  }

  struct Dfs {
    const Impl& p;
    std::size_t limit;
    std::vector<DroneSlot> drones;
    std::vector<int> assignment, best;
    AssignmentScore best_score{-1, 0, 0};
    std::size_t visited = 0;
    double flight = 0.0;  // flight time (home to home) of the drones as placed so far

    void run(std::size_t i, int covered, int late) {
      if (++visited > limit && best_score.covered_shots >= 0) return;
      if (i == p.seqs.size()) {
        AssignmentScore sc{covered, late, 0.0};
        for (std::size_t d = 0; d < drones.size(); ++d) sc.flight_time += p.with_return(drones[d], d);
        if (best_score.covered_shots < 0 || sc.better_than(best_score)) {
          best_score = sc;
          best = assignment;
        }
        return;
      }
      // Bound: even covering everything left cannot beat the best (or only tie it with more late arrivals).
      const int could = covered + p.shots_from[i];
      if (could < best_score.covered_shots) return;
      if (could == best_score.covered_shots && late > best_score.late) return;
      // Flight time only grows: once nothing better can be covered, a costlier branch is done.
      if (could == best_score.covered_shots && late == best_score.late && flight >= best_score.flight_time - 1e-9) {
        return;
      }
      // The drones that can take it, cheapest (least added flight time) first: the first leaf is the
      // greedy plan, and good plans come early for the bound.
      std::vector<std::pair<double, std::size_t>> options;
      for (std::size_t d = 0; d < drones.size(); ++d) {
        DroneSlot trial = drones[d];
        bool is_late = false;
        if (p.place(i, d, trial, is_late).empty()) {
          options.emplace_back(p.with_return(trial, d) - p.with_return(drones[d], d), d);
        }
      }
      std::sort(options.begin(), options.end());
      for (const auto& [cost, d] : options) {
        const DroneSlot saved = drones[d];
        bool is_late = false;
        (void)p.place(i, d, drones[d], is_late);
        assignment[i] = static_cast<int>(d);
        flight += cost;
        run(i + 1, covered + static_cast<int>(p.seqs[i].shots.size()), late + (is_late ? 1 : 0));
        flight -= cost;
        drones[d] = saved;
      }
      assignment[i] = -1;
      run(i + 1, covered, late);
    }
  };
};

AssignmentProblem::AssignmentProblem(const Mission& mission, const PlannerSettings& settings,
                                     const std::vector<Sequence>& sequences, const std::vector<Pose>& start_pose,
                                     const std::vector<Pose>& end_pose, const std::vector<DroneStart>& starts)
    : impl_(std::make_unique<Impl>(
          Impl{mission, settings, sequences, starts.empty() ? default_starts(mission) : starts, {}, {}, {}, {}})) {
  const TransitPlanner transit(mission.map, PathPlannerSettings{settings.zone_margin}, settings.transit);
  double slowest = std::numeric_limits<double>::infinity(), slowest_climb = slowest;
  for (std::size_t k = 0; k < mission.drones.size(); ++k) {
    slowest = std::min(slowest, impl_->speed(k));
    slowest_climb = std::min(slowest_climb, impl_->timing(k).climb_rate);
  }
  const TransitSpeeds any_drone{slowest, slowest_climb};
  const std::size_t n = sequences.size(), m = mission.drones.size();
  impl_->home_to_start.assign(m, std::vector<Leg>(n));
  impl_->end_to_home.assign(n, std::vector<Leg>(m));
  impl_->end_to_start.assign(n, std::vector<Leg>(n));
  for (std::size_t k = 0; k < m; ++k) {
    const Vec3 above_home = mission.drones[k].home + Vec3(0, 0, settings.takeoff_altitude);
    const Vec3 first = impl_->starts[k].airborne ? impl_->starts[k].position : above_home;
    for (std::size_t i = 0; i < n; ++i) {
      const TransitSpeeds own{impl_->speed(k), impl_->timing(k).climb_rate};
      impl_->home_to_start[k][i] = leg(transit, first, start_pose[i].position, own);
      impl_->end_to_home[i][k] = leg(transit, end_pose[i].position, above_home, own);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i != j) impl_->end_to_start[i][j] = leg(transit, end_pose[i].position, start_pose[j].position, any_drone);
    }
  }
  impl_->shots_from.assign(n + 1, 0);
  for (std::size_t i = n; i-- > 0;) {
    impl_->shots_from[i] = impl_->shots_from[i + 1] + static_cast<int>(sequences[i].shots.size());
  }
}

AssignmentProblem::~AssignmentProblem() = default;

std::optional<AssignmentScore> AssignmentProblem::score(const std::vector<int>& assignment, std::string* why) const {
  std::vector<DroneSlot> drones(impl_->mission.drones.size());
  AssignmentScore sc;
  for (std::size_t i = 0; i < impl_->seqs.size(); ++i) {
    if (assignment[i] < 0) continue;
    const auto d = static_cast<std::size_t>(assignment[i]);
    bool late = false;
    const std::string reason = impl_->place(i, d, drones[d], late);
    if (!reason.empty()) {
      if (why != nullptr)
        *why = impl_->mission.drones[d].id + ", at " + impl_->seqs[i].shots.front()->id + ": " + reason;
      return std::nullopt;
    }
    sc.covered_shots += static_cast<int>(impl_->seqs[i].shots.size());
    sc.late += late ? 1 : 0;
  }
  for (std::size_t d = 0; d < drones.size(); ++d) sc.flight_time += impl_->with_return(drones[d], d);
  return sc;
}

std::vector<int> AssignmentProblem::solve(std::size_t node_limit, AssignmentScore& best, std::size_t& visited) const {
  Impl::Dfs dfs{*impl_, node_limit, std::vector<DroneSlot>(impl_->mission.drones.size()),
                std::vector<int>(impl_->seqs.size(), -1), std::vector<int>(impl_->seqs.size(), -1)};
  dfs.run(0, 0, 0);
  best = dfs.best_score;
  visited = dfs.visited;
  return dfs.best;
}

std::string AssignmentProblem::why_not(const std::vector<int>& assignment, std::size_t i) const {
  // Give it to each drone in turn, the rest as assigned: what breaks.
  std::string out;
  for (std::size_t d = 0; d < impl_->mission.drones.size(); ++d) {
    std::vector<int> trial = assignment;
    trial[i] = static_cast<int>(d);
    std::string why;
    if (score(trial, &why)) {
      why = impl_->mission.drones[d].id + ": could take it, but the search stopped before finding that";
    }
    out += (out.empty() ? "" : "; ") + why;
  }
  return out;
}

}  // namespace cf::planner
