#include "cf/common/shots/shot_geometry.hpp"

#include <algorithm>
#include <utility>

namespace cf {
namespace {

// d/dheading of Rz(heading) * v.
Vec3 rotate_derivative(double heading, const Vec3& v) {
  const Vec3 r = yaw_rotation(heading) * v;
  return {-r.y(), r.x(), 0.0};
}

bool offset_shot(ShotType t) {
  return t == ShotType::Chase || t == ShotType::Lead || t == ShotType::Flyby || t == ShotType::Lateral ||
         t == ShotType::Establish;
}

}  // namespace

double trailer_length(const ShotSpec& shot) {
  constexpr double kShortest = 5.0;
  // Following a target, the bar alone turns the frame: as it turns at a bend, the drone at the end of
  // an offset of length r is swung with r / bar times the bar's angular acceleration. A bar as long as
  // the offset keeps that within a drone's few m/s^2 at a rider's bend (a lead 15 m ahead on a 7.5 m bar
  // asked for ~6 m/s^2 and overshot by 3 m; tests/bench/tracker_bench). On a rail, offsets follow the
  // rail's own curve and the bar only smooths the frame.
  const double per_offset = shot.rt_mode == RtMode::ActualTarget ? 1.0 : 0.5;
  const auto& p = shot.params;
  const double offset = std::max({std::abs(p.y_0), std::abs(p.x_s), std::abs(p.x_e), std::abs(p.r_0)});
  return std::max(kShortest, per_offset * offset);
}

double rail_corner_radius(const ShotSpec& shot) {
  constexpr double kPerSideways = 2.0;
  constexpr double kPerBar = 1.5;
  const bool sideways = shot.type == ShotType::Lateral || shot.type == ShotType::Flyby;
  return std::max(kPerBar * trailer_length(shot), sideways ? kPerSideways * std::abs(shot.params.y_0) : 0.0);
}

Rail shot_rail(const ShotSpec& shot) {
  return Rail::rounded(shot.rt_path, rail_corner_radius(shot), deg2rad(shot.rt_heading_deg));
}

namespace {

// The rail, run on straight beyond its ends.
Vec3 rail_point(const Rail& rail, double s) {
  if (s < 0.0) return rail.point_at(0.0) + s * rail.tangent_at(0.0);
  if (s > rail.length()) return rail.point_at(rail.length()) + (s - rail.length()) * rail.tangent_at(rail.length());
  return rail.point_at(s);
}

}  // namespace

ShotGeometry::ShotGeometry(const ShotSpec& shot) : shot_(shot) {
  if (offset_shot(shot.type) && shot.rt_mode != RtMode::ActualTarget) {
    Rail rail = shot_rail(shot);
    if (rail.length() > 0.0) rail_ = std::move(rail);
  }
}

Vec3 ShotGeometry::offset(double tau) const {
  const auto& p = shot_.params;
  const double x = shot_.type == ShotType::Lateral ? 0.0 : ramp(p.x_s, p.x_e, tau);
  const double y = (shot_.type == ShotType::Lateral || shot_.type == ShotType::Flyby) ? p.y_0 : 0.0;
  const double z = shot_.type == ShotType::Establish ? ramp(p.z_s, p.z_e, tau) : p.z_0;
  return {x, y, z};
}

Vec3 ShotGeometry::offset_rate(double tau) const {
  const auto& p = shot_.params;
  const bool running = tau >= 0 && tau < shot_.duration;
  const double dx = (shot_.type == ShotType::Lateral || !running) ? 0.0 : ramp_rate(p.x_s, p.x_e);
  const double dz = (shot_.type == ShotType::Establish && running) ? ramp_rate(p.z_s, p.z_e) : 0.0;
  return {dx, 0.0, dz};
}

double ShotGeometry::ramp(double start, double end, double tau) const {
  const double u = shot_.duration > 0 ? std::clamp(tau / shot_.duration, 0.0, 1.0) : 1.0;
  return start + (end - start) * u;
}

double ShotGeometry::ramp_rate(double start, double end) const {
  return shot_.duration > 0 ? (end - start) / shot_.duration : 0.0;
}

Vec3 ShotGeometry::position(const RtFrame& frame, const RtFrame& start, double tau) const {
  const auto& p = shot_.params;
  switch (shot_.type) {
    case ShotType::Static:
      return start.origin + Vec3(0, 0, p.z_0);
    case ShotType::Elevator:
      return start.origin + Vec3(0, 0, ramp(p.z_s, p.z_e, tau));
    case ShotType::FlyThrough:
      return frame.origin + Vec3(0, 0, p.z_0);
    case ShotType::Orbit: {
      const double az = frame.heading + deg2rad(p.azimuth_s + p.angular_speed * tau);
      return frame.origin + Vec3(p.r_0 * std::cos(az), p.r_0 * std::sin(az), p.z_0);
    }
    default:
      break;
  }
  const Vec3 o = offset(tau);
  if (rail_) {
    const double at = frame.s + o.x();
    const Vec3 t = rail_->tangent_at(at);
    const Vec3 left = Vec3(-t.y(), t.x(), 0.0).normalized();
    return rail_point(*rail_, at) + o.y() * left + Vec3(0, 0, o.z());
  }
  return frame.origin + yaw_rotation(frame.heading) * o;
}

Vec3 ShotGeometry::velocity(const RtFrame& frame, double tau) const {
  const auto& p = shot_.params;
  const bool running = tau >= 0 && tau < shot_.duration;
  switch (shot_.type) {
    case ShotType::Static:
      return Vec3::Zero();
    case ShotType::Elevator:
      return Vec3(0, 0, running ? ramp_rate(p.z_s, p.z_e) : 0.0);
    case ShotType::FlyThrough:
      return frame.velocity;
    case ShotType::Orbit: {
      const double az = frame.heading + deg2rad(p.azimuth_s + p.angular_speed * tau);
      const double rate = frame.heading_rate + (tau < shot_.duration ? deg2rad(p.angular_speed) : 0.0);
      return frame.velocity + rate * p.r_0 * Vec3(-std::sin(az), std::cos(az), 0);
    }
    default:
      break;
  }
  if (!offset_shot(shot_.type)) return frame.velocity;
  const Vec3 o = offset(tau);
  const Vec3 rate = offset_rate(tau);
  if (rail_) {
    // d/dt of rail(s + x) + y left(s + x): the point along the rail moves at s' + x', and beside it
    // a point y to the left moves (1 - y kappa) times as fast.
    const double at = frame.s + o.x();
    // (A rail's curvature is zero at its ends, as it is on the straight run beyond them.)
    const Vec3 t = rail_->tangent_at(at);
    const Vec3 level = Vec3(t.x(), t.y(), 0.0).normalized();
    const double along = frame.s_rate + rate.x();
    return along * (t - o.y() * rail_->curvature_at(at) * level) + Vec3(0, 0, rate.z());
  }
  return frame.velocity + frame.heading_rate * rotate_derivative(frame.heading, o) + yaw_rotation(frame.heading) * rate;
}

// The drone's heading, by shot: along an orbit's tangent, along the trailer heading for shots that fly
// forward with the action (fly-through, chase), else toward what the camera films (so the gimbal pan
// stays near its centre).
double ShotGeometry::drone_yaw(const RtFrame& frame, double tau, const Vec3& camera_direction) const {
  const auto& p = shot_.params;
  if (shot_.type == ShotType::Orbit && p.angular_speed != 0.0) {
    const double az = frame.heading + deg2rad(p.azimuth_s + p.angular_speed * tau);
    return wrap_angle(az + (p.angular_speed > 0 ? kPi / 2 : -kPi / 2));
  }
  if (shot_.type == ShotType::FlyThrough || shot_.type == ShotType::Chase) {
    // Along its own way: on a rail, the rail's heading where the drone is on it.
    if (rail_) return rail_->heading_at(frame.s + offset(tau).x());
    return frame.heading;
  }
  // Filming straight down, the bearing of the line of sight is noise: within the nadir cone the heading
  // blends back to the RT's, as the camera's own up does (level_look_rotation).
  const Vec2 h = camera_direction.head<2>();
  if (h.norm() < 1e-9) return frame.heading;
  const double share = std::min(1.0, h.norm() / std::sin(kNadirCone));
  return wrap_angle(frame.heading + share * wrap_angle(std::atan2(h.y(), h.x()) - frame.heading));
}

ShotReference ShotGeometry::reference(const RtFrame& frame, const RtFrame& start, double tau,
                                      const std::optional<Vec3>& st_point) const {
  ShotReference ref;
  ref.position = position(frame, start, tau);
  ref.velocity = velocity(frame, tau);
  const auto& p = shot_.params;
  if (shot_.st_type == StType::None || !st_point) {
    const double pan = deg2rad(ramp(p.pan_s, p.pan_e, tau));
    const double tilt = deg2rad(ramp(p.tilt_s, p.tilt_e, tau));
    ref.camera_direction = direction_from_pan_tilt(frame.heading + pan, tilt);
  } else {
    const Vec3 los = *st_point - ref.position;
    ref.camera_direction = los.norm() > 1e-6 ? Vec3(los.normalized()) : Vec3(-Vec3::UnitZ());
  }
  ref.yaw = drone_yaw(frame, tau, ref.camera_direction);
  return ref;
}

VirtualTrajectory::VirtualTrajectory(const ShotSpec& shot) : rail_(shot_rail(shot)), speed_(shot.rt_speed) {}

ShotClock run_up_clock(double tau, double run_up) {
  if (tau >= 0.0) return {tau, 1.0};
  if (run_up <= 0.0) return {0.0, 0.0};
  const double x = std::clamp((tau + run_up) / run_up, 0.0, 1.0);
  return {-run_up * (0.5 - x * x * x + 0.5 * x * x * x * x), x * x * (3.0 - 2.0 * x)};
}

VirtualTrajectory::VirtualTrajectory(Rail rail, double speed, double start)
    : rail_(std::move(rail)), speed_(speed), start_(start) {}

RtFrame VirtualTrajectory::frame_at(double tau) const {
  RtFrame f;
  const double speed = rail_.length() > 0.0 ? speed_ : 0.0;
  const double s = start_ + speed * tau;
  if (s < 0.0) {
    const Vec3 tangent = rail_.tangent_at(0.0);
    f.origin = rail_.point_at(0.0) + s * tangent;
    f.heading = rail_.heading_at(0.0);
    f.velocity = speed * tangent;
    f.s = s;
    f.s_rate = speed;
    return f;
  }
  f.s = std::min(s, rail_.length());
  f.origin = rail_.point_at(s);
  f.heading = rail_.heading_at(f.s);
  const bool moving = speed > 0 && s < rail_.length();
  f.velocity = moving ? Vec3(speed * rail_.tangent_at(s)) : Vec3::Zero();
  f.s_rate = moving ? speed : 0.0;
  return f;
}

RtFrame projected_on_rail(const Rail& rail, const Vec3& target_position, const Vec3& target_velocity) {
  const double s = rail.project(target_position);
  RtFrame f;
  f.origin = rail.point_at(s);
  f.heading = rail.heading_at(s);
  const Vec3 tangent = rail.tangent_at(s);
  const bool on_rail = s > 0.0 && s < rail.length();
  f.s_rate = on_rail ? std::max(0.0, target_velocity.dot(tangent)) : 0.0;
  f.velocity = f.s_rate * tangent;
  f.s = s;
  return f;
}

}  // namespace cf
