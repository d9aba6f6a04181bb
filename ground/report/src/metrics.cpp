#include <algorithm>

#include "cf/common/shots/camera_model.hpp"
#include "cf/common/shots/shot_geometry.hpp"
#include "cf/common/shots/trailer_reference.hpp"
#include "cf/report/report.hpp"

namespace cf::report {
namespace {

// The RT frame that the shot was meant to follow, from ground truth: the true RT (the rail, the true
// target's projection on it, or the true target) towing the shot's trailer, whose bar is the frame's
// heading. Calls go forward in time; the first one places the trailer.
class IdealRt {
 public:
  IdealRt(const ShotSpec& shot, const Truth& truth)
      : shot_(shot), truth_(truth), rt_(shot), trailer_(trailer_length(shot)) {}
  RtFrame at(double t, double tau) {
    RtFrame raw = true_rt(t, tau);
    if (!last_t_) {
      if (shot_.rt_mode == RtMode::ActualTarget && !shot_.rt_heading_given) raw.heading = start_heading(t, raw.heading);
      trailer_.reset(raw);
      last_t_ = t;
      return raw;
    }
    const double dt = t - *last_t_;
    last_t_ = t;
    return trailer_.update(raw, dt);
  }

 private:
  RtFrame true_rt(double t, double tau) const {
    switch (shot_.rt_mode) {
      case RtMode::VirtualTraj:
        return rt_.frame_at(tau);
      case RtMode::VirtualPath: {
        const auto target = truth_.target_at(shot_.rt_target, t);
        if (!target) return projected_on_rail(rt_.rail(), rt_.rail().point_at(0.0), Vec3::Zero());
        return projected_on_rail(rt_.rail(), target->p, target->v);
      }
      case RtMode::ActualTarget: {
        RtFrame f;
        f.heading = deg2rad(shot_.rt_heading_deg);  // as planned, until the bar turns
        const auto target = truth_.target_at(shot_.rt_target, t);
        if (!target) return f;
        f.origin = target->p;
        f.velocity = target->v;
        return f;
      }
    }
    return {};
  }

  // An actual-target shot without a heading of its own starts along the way its target truly goes then
  // (as the planner expects it to: its velocity, or where it is a second later if it stands still).
  [[nodiscard]] double start_heading(double t, double fallback) const {
    const auto now = truth_.target_at(shot_.rt_target, t);
    const auto later = truth_.target_at(shot_.rt_target, t + 1.0);
    if (!now) return fallback;
    const Vec3 way = now->v.head<2>().norm() > 0.5 ? now->v : later ? Vec3(later->p - now->p) : Vec3();
    return way.head<2>().norm() > 1e-3 ? std::atan2(way.y(), way.x()) : fallback;
  }

  const ShotSpec& shot_;
  const Truth& truth_;
  VirtualTrajectory rt_;  // its rail is a virtual-path RT's too
  TrailerReference trailer_;
  std::optional<double> last_t_;
};

double rms(double sum_sq, std::size_t n) {
  return n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
}

}  // namespace

ShotMetrics shot_metrics(const ShotSpec& shot, const std::vector<DroneSample>& drone, const Truth& truth, double start,
                         double end, double settle, const std::vector<Span>& by_hand) {
  ShotMetrics m;
  const ShotGeometry geometry(shot);
  IdealRt rt(shot, truth);
  const RtFrame start_frame = rt.at(start, 0.0);
  double pos_sq = 0, pos_settled_sq = 0, point_sq = 0, point_settled_sq = 0, jerk_sq = 0, rate_sq = 0;
  std::size_t settled = 0, jerks = 0, framed = 0, central = 0, pointed = 0, pointed_settled = 0;
  const CameraIntrinsics lens = intrinsics_for_zoom(framing_zoom(shot.framing));
  const DroneSample* prev = nullptr;
  struct SecondSums {
    double pointing_sq = 0.0, position_sq = 0.0;
    std::size_t n = 0, pointed = 0;
  };
  std::vector<SecondSums> by_second;
  for (const auto& s : drone) {
    if (s.t < start || s.t > end) continue;
    const double tau = s.t - start;
    const RtFrame f = rt.at(s.t, tau);
    std::optional<Vec3> st_point;
    if (shot.st_type == StType::Virtual) st_point = f.origin;
    if (shot.st_type == StType::Real) {
      if (const auto target = truth.target_at(shot.st_target, s.t)) st_point = target->p;
    }
    const ShotReference ideal = geometry.reference(f, start_frame, tau, st_point);
    const double e = (s.p - ideal.position).norm();
    const Vec3 wanted = st_point ? Vec3(*st_point - s.p) : ideal.camera_direction;
    const double pointing = rad2deg(angle_between(s.camera * Vec3::UnitX(), wanted));
    const bool hand = std::any_of(by_hand.begin(), by_hand.end(),
                                  [&](const Span& h) { return s.t >= h.start && s.t <= h.end + settle; });
    pos_sq += e * e;
    const auto second = static_cast<std::size_t>(tau);
    if (by_second.size() <= second) by_second.resize(second + 1);
    by_second[second].position_sq += e * e;
    ++by_second[second].n;
    if (hand) {
      ++m.by_hand_samples;
    } else {
      point_sq += pointing * pointing;
      ++pointed;
      by_second[second].pointing_sq += pointing * pointing;
      ++by_second[second].pointed;
      m.pointing_error_max_deg = std::max(m.pointing_error_max_deg, pointing);
    }
    m.position_error_max = std::max(m.position_error_max, e);
    const Vec2 flown = s.v.head<2>();
    const Vec2 wanted_way = ideal.velocity.head<2>();
    m.max_speed = std::max(m.max_speed, flown.norm());
    constexpr double kMoving = 1.0;  // m/s
    if (flown.norm() > kMoving && wanted_way.norm() > kMoving) {
      const double off = std::acos(std::clamp(flown.normalized().dot(wanted_way.normalized()), -1.0, 1.0));
      m.travel_direction_error_max_deg = std::max(m.travel_direction_error_max_deg, rad2deg(off));
    }
    if (tau >= settle) {
      pos_settled_sq += e * e;
      ++settled;
      if (!hand) {
        point_settled_sq += pointing * pointing;
        ++pointed_settled;
      }
      if (st_point && !hand) {
        ++framed;
        const auto pixel = project(lens, s.camera.toRotationMatrix(), s.p, *st_point);
        if (pixel && in_central_third(lens, *pixel)) ++central;
      }
    }
    rate_sq += std::pow(rad2deg(s.gimbal_rate.norm()), 2);
    if (prev && s.t > prev->t) {
      jerk_sq += ((s.a - prev->a) / (s.t - prev->t)).squaredNorm();
      ++jerks;
    }
    prev = &s;
    m.ideal_path.push_back(ideal.position);
    ++m.samples;
  }
  m.position_error_rms = rms(pos_sq, m.samples);
  m.position_error_rms_settled = rms(pos_settled_sq, settled);
  m.pointing_error_rms_deg = rms(point_sq, pointed);
  m.pointing_error_rms_settled_deg = rms(point_settled_sq, pointed_settled);
  m.jerk_rms = rms(jerk_sq, jerks);
  m.gimbal_rate_rms_deg = rms(rate_sq, m.samples);
  for (const auto& b : by_second) {
    m.pointing_error_by_second_deg.push_back(rms(b.pointing_sq, b.pointed));
    m.position_error_by_second_m.push_back(rms(b.position_sq, b.n));
  }
  if (framed > 0) m.st_in_central_third = static_cast<double>(central) / static_cast<double>(framed);
  return m;
}

Closest closest_pair(const std::vector<DroneSample>& a, double ground_a, const std::vector<DroneSample>& b,
                     double ground_b, double from, double to) {
  // Two drones' rows come from one simulator (the same instants) or from one each (a simulator per
  // drone: instants of their own). b is read at each of a's instants, between its two rows around it.
  constexpr double kMaxGap = 0.1;  // s between b's rows: more is a gap in its record, not a position
  Closest c;
  std::size_t k = 0;
  for (const auto& sa : a) {
    if (sa.t < from - 1e-6) continue;
    if (sa.t > to + 1e-6) break;
    while (k + 1 < b.size() && b[k + 1].t <= sa.t + 1e-9) ++k;
    if (k >= b.size() || b[k].t > sa.t + 1e-6) continue;
    Vec3 pb = b[k].p;
    if (std::abs(b[k].t - sa.t) > 1e-6) {
      if (k + 1 >= b.size() || b[k + 1].t - b[k].t > kMaxGap) continue;
      const double w = (sa.t - b[k].t) / (b[k + 1].t - b[k].t);
      pb = b[k].p + w * (b[k + 1].p - b[k].p);
    }
    if (sa.p.z() < ground_a + 0.5 || pb.z() < ground_b + 0.5) continue;  // on the ground
    const double d = (sa.p - pb).norm();
    if (d < c.distance) c = {d, sa.t};
  }
  return c;
}

std::pair<double, double> min_separation(const Truth& truth, const Mission& mission) {
  Closest best;
  for (std::size_t i = 0; i < mission.drones.size(); ++i) {
    const auto a = truth.drones.find(mission.drones[i].id);
    if (a == truth.drones.end()) continue;
    for (std::size_t j = i + 1; j < mission.drones.size(); ++j) {
      const auto b = truth.drones.find(mission.drones[j].id);
      if (b == truth.drones.end()) continue;
      const Closest c = closest_pair(a->second, mission.drones[i].home.z(), b->second, mission.drones[j].home.z(),
                                     -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
      if (c.distance < best.distance) best = c;
    }
  }
  return {best.distance, best.time};
}

}  // namespace cf::report
