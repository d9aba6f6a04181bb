#include "cf/components/convert.hpp"

#include <cmath>

namespace cf::convert {

msg::Vec3 to_msg(const Vec3& v) {
  msg::Vec3 m;
  m.x(v.x()), m.y(v.y()), m.z(v.z());
  return m;
}
Vec3 from_msg(const msg::Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
msg::GeoPoint to_msg(const GeoPoint& g) {
  msg::GeoPoint m;
  m.lat(g.lat), m.lon(g.lon), m.alt(g.alt);
  return m;
}
GeoPoint from_msg(const msg::GeoPoint& g) {
  return {g.lat(), g.lon(), g.alt()};
}
msg::Quaternion to_msg(const Quat& q) {
  msg::Quaternion m;
  m.w(q.w()), m.x(q.x()), m.y(q.y()), m.z(q.z());
  return m;
}
Quat from_msg(const msg::Quaternion& q) {
  return Quat(q.w(), q.x(), q.y(), q.z());
}

// Enums map one-to-one by position: the IDL and the model list them in the same order.
template <typename To, typename From>
To same_order(From v) {
  return static_cast<To>(static_cast<int>(v));
}
// Each pair of enums is listed in the same order in the IDL and in the model; the assertion on the last
// enumerator turns a reordering or an addition on one side only into a build error.
#define CF_SAME_ORDER_ENUM(Model, Msg, model_last, msg_last)                            \
  static_assert(static_cast<int>(Model::model_last) == static_cast<int>(msg::msg_last), \
                #Model " and msg::" #Msg " differ");                                    \
  msg::Msg to_msg(Model v) {                                                            \
    return same_order<msg::Msg>(v);                                                     \
  }                                                                                     \
  Model from_msg(msg::Msg v) {                                                          \
    return same_order<Model>(v);                                                        \
  }

CF_SAME_ORDER_ENUM(ActionKind, ActionKind, Shoot, ACTION_SHOOT)
CF_SAME_ORDER_ENUM(ActionState, ActionState, Cancelled, ACTION_CANCELLED)
CF_SAME_ORDER_ENUM(SchedulerState, SchedulerState, Emergency, SCHEDULER_EMERGENCY)
CF_SAME_ORDER_ENUM(FlightState, FlightState, Emergency, FLIGHT_EMERGENCY)
CF_SAME_ORDER_ENUM(AvoidanceRole, AvoidanceRole, Shooting, ROLE_SHOOTING)
CF_SAME_ORDER_ENUM(EventSource, EventSource, Scheduled, EVENT_SCHEDULED)
CF_SAME_ORDER_ENUM(TargetSource, TargetSource, GpsVisual, TARGET_GPS_VISUAL)
CF_SAME_ORDER_ENUM(AlarmKind, AlarmKind, Autopilot, ALARM_AUTOPILOT)
#undef CF_SAME_ORDER_ENUM

static_assert(static_cast<int>(ShotType::Orbit) == static_cast<int>(msg::SHOT_ORBIT));
static_assert(static_cast<int>(Framing::OverTheShoulder) == static_cast<int>(msg::FRAMING_OVER_THE_SHOULDER));
static_assert(static_cast<int>(RtMode::ActualTarget) == static_cast<int>(msg::RT_ACTUAL_TARGET));
static_assert(static_cast<int>(StType::Real) == static_cast<int>(msg::ST_REAL));
static_assert(static_cast<int>(GpsFix::Rtk) == static_cast<int>(msg::GPS_RTK));
static_assert(static_cast<int>(ExecutorOrderKind::Stop) == static_cast<int>(msg::EXEC_STOP));

namespace {

msg::ShotParams params_to_msg(const ShotParams& p) {
  msg::ShotParams m;
  m.pan_s(p.pan_s), m.tilt_s(p.tilt_s), m.pan_e(p.pan_e), m.tilt_e(p.tilt_e);
  m.z_0(p.z_0), m.z_s(p.z_s), m.z_e(p.z_e), m.x_s(p.x_s), m.x_e(p.x_e), m.y_0(p.y_0);
  m.r_0(p.r_0), m.azimuth_s(p.azimuth_s), m.angular_speed(p.angular_speed);
  return m;
}

ShotParams params_from_msg(const msg::ShotParams& m) {
  ShotParams p;
  p.pan_s = m.pan_s(), p.tilt_s = m.tilt_s(), p.pan_e = m.pan_e(), p.tilt_e = m.tilt_e();
  p.z_0 = m.z_0(), p.z_s = m.z_s(), p.z_e = m.z_e(), p.x_s = m.x_s(), p.x_e = m.x_e(), p.y_0 = m.y_0();
  p.r_0 = m.r_0(), p.azimuth_s = m.azimuth_s(), p.angular_speed = m.angular_speed();
  return p;
}

std::vector<msg::GeoPoint> to_geo(const std::vector<Vec3>& pts, const LocalFrame& frame) {
  std::vector<msg::GeoPoint> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(to_msg(frame.to_geo(p)));
  return out;
}

std::vector<Vec3> to_enu(const std::vector<msg::GeoPoint>& pts, const LocalFrame& frame) {
  std::vector<Vec3> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(frame.to_enu(from_msg(p)));
  return out;
}

bool finite(const msg::Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}
bool finite(const msg::GeoPoint& g) {
  return std::isfinite(g.lat()) && std::isfinite(g.lon()) && std::isfinite(g.alt());
}

}  // namespace

msg::Plan to_msg(const DronePlan& plan) {
  const LocalFrame frame(plan.origin);
  msg::Plan m;
  m.drone_id(plan.drone_id);
  m.mission_id(plan.mission_id);
  m.revision(plan.revision);
  m.stamp(plan.stamp);
  m.origin(to_msg(plan.origin));
  for (const auto& a : plan.actions) {
    msg::Action ma;
    ma.index(a.index);
    ma.action_id(a.id);
    ma.kind(to_msg(a.kind));
    ma.planned_start(a.planned_start);
    ma.planned_end(a.planned_end);
    ma.run_up(a.run_up);
    msg::NavigationAction nav;
    nav.waypoints(to_geo(a.navigation.waypoints, frame));
    nav.speed(a.navigation.speed);
    nav.has_yaw(a.navigation.yaw.has_value());
    nav.yaw_deg(a.navigation.yaw ? rad2deg(*a.navigation.yaw) : 0.0);
    nav.has_look_at(a.navigation.look_at.has_value());
    if (a.navigation.look_at) nav.look_at(to_msg(frame.to_geo(*a.navigation.look_at)));
    ma.navigation(nav);
    if (a.kind == ActionKind::Shoot) {
      const ShotSpec& s = a.shot;
      msg::ShootingAction sh;
      sh.shot_id(s.id);
      sh.shot_type(same_order<msg::ShotType>(s.type));
      sh.framing(same_order<msg::FramingType>(s.framing));
      sh.start_event(s.start_event);
      sh.start_delay(s.start_delay);
      sh.duration(s.duration);
      sh.rt_path(to_geo(s.rt_path, frame));
      sh.rt_speed(s.rt_speed);
      sh.rt_mode(same_order<msg::RtMode>(s.rt_mode));
      sh.rt_id(s.rt_target);
      sh.rt_heading_deg(s.rt_heading_deg);
      sh.st_type(same_order<msg::StType>(s.st_type));
      sh.st_id(s.st_target);
      sh.st_source(to_msg(s.st_source));
      sh.params(params_to_msg(s.params));
      ma.shooting(sh);
    }
    m.actions().push_back(ma);
  }
  msg::SafetyMap safety;
  safety.landing_sites(to_geo(plan.safety.landing_sites, frame));
  safety.geofence(to_geo(plan.safety.geofence, frame));
  for (const auto& z : plan.safety.no_fly_zones) {
    msg::ZonePrism prism;
    prism.polygon(to_geo(z.polygon, frame));
    prism.floor(z.floor);
    prism.ceiling(z.ceiling);
    safety.no_fly_zones().push_back(prism);
  }
  safety.endurance(plan.safety.endurance);
  safety.cruise_speed(plan.safety.cruise_speed);
  safety.margin(plan.safety.margin);
  m.safety(safety);
  return m;
}

DronePlan from_msg(const msg::Plan& m) {
  DronePlan plan;
  plan.drone_id = m.drone_id();
  plan.mission_id = m.mission_id();
  plan.revision = m.revision();
  plan.stamp = m.stamp();
  plan.origin = from_msg(m.origin());
  const LocalFrame frame(plan.origin);
  for (const auto& ma : m.actions()) {
    PlannedAction a;
    a.index = ma.index();
    a.id = ma.action_id();
    a.kind = from_msg(ma.kind());
    a.planned_start = ma.planned_start();
    a.planned_end = ma.planned_end();
    a.run_up = ma.run_up();
    a.navigation.waypoints = to_enu(ma.navigation().waypoints(), frame);
    a.navigation.speed = ma.navigation().speed();
    if (ma.navigation().has_yaw()) a.navigation.yaw = deg2rad(ma.navigation().yaw_deg());
    if (ma.navigation().has_look_at()) a.navigation.look_at = frame.to_enu(from_msg(ma.navigation().look_at()));
    if (a.kind == ActionKind::Shoot) {
      const auto& sh = ma.shooting();
      ShotSpec& s = a.shot;
      s.id = sh.shot_id();
      s.type = same_order<ShotType>(sh.shot_type());
      s.framing = same_order<Framing>(sh.framing());
      s.start_event = sh.start_event();
      s.start_delay = sh.start_delay();
      s.duration = sh.duration();
      s.rt_path = to_enu(sh.rt_path(), frame);
      s.rt_speed = sh.rt_speed();
      s.rt_mode = same_order<RtMode>(sh.rt_mode());
      s.rt_target = sh.rt_id();
      s.rt_heading_deg = sh.rt_heading_deg();
      s.st_type = same_order<StType>(sh.st_type());
      s.st_target = sh.st_id();
      s.st_source = from_msg(sh.st_source());
      s.params = params_from_msg(sh.params());
    }
    plan.actions.push_back(a);
  }
  plan.safety.landing_sites = to_enu(m.safety().landing_sites(), frame);
  plan.safety.geofence = to_enu(m.safety().geofence(), frame);
  for (const auto& z : m.safety().no_fly_zones()) {
    plan.safety.no_fly_zones.push_back({"", to_enu(z.polygon(), frame), z.floor(), z.ceiling()});
  }
  plan.safety.endurance = m.safety().endurance();
  plan.safety.cruise_speed = m.safety().cruise_speed();
  plan.safety.margin = m.safety().margin();
  return plan;
}

msg::ExecutorCommand to_msg(const ExecutorOrder& order, const std::string& drone_id, const GeoPoint& origin) {
  DronePlan one;
  one.drone_id = drone_id;
  one.origin = origin;
  one.actions = {order.action};
  msg::ExecutorCommand c;
  c.drone_id(drone_id);
  c.seq(order.seq);
  c.kind(same_order<msg::ExecutorCommandKind>(order.kind));
  c.planned_action(to_msg(one).actions().front());
  c.origin(to_msg(origin));
  c.start_time(order.start_time);
  return c;
}

ExecutorOrder from_msg(const msg::ExecutorCommand& c) {
  msg::Plan one;
  one.drone_id(c.drone_id());
  one.origin(c.origin());
  one.actions().push_back(c.planned_action());
  ExecutorOrder order;
  order.seq = c.seq();
  order.kind = same_order<ExecutorOrderKind>(c.kind());
  order.action = from_msg(one).actions.front();
  order.start_time = c.start_time();
  return order;
}

msg::ExecutorStatus to_msg(const ExecutorReport& r, const std::string& drone_id, double stamp) {
  msg::ExecutorStatus s;
  s.drone_id(drone_id);
  s.command_seq(r.command_seq);
  s.action_index(r.action_index);
  s.state(to_msg(r.state));
  s.start_time(r.start_time);
  s.end_time(r.end_time);
  s.reason(r.reason);
  s.non_finite(r.non_finite);
  s.stamp(stamp);
  return s;
}

ExecutorReport from_msg(const msg::ExecutorStatus& s) {
  ExecutorReport r;
  r.command_seq = s.command_seq();
  r.action_index = s.action_index();
  r.state = from_msg(s.state());
  r.start_time = s.start_time();
  r.end_time = s.end_time();
  r.reason = s.reason();
  r.non_finite = s.non_finite();
  return r;
}

msg::Alarm to_msg(const AlarmReport& a) {
  msg::Alarm m;
  m.source(a.source);
  m.kind(to_msg(a.kind));
  m.target_drone(a.target_drone);
  m.message(a.message);
  m.stamp(a.stamp);
  return m;
}

AlarmReport from_msg(const msg::Alarm& m) {
  return {m.source(), from_msg(m.kind()), m.target_drone(), m.message(), m.stamp()};
}

std::string check(const msg::Alarm& a) {
  if (a.source().empty()) return "alarm without a source";
  if (static_cast<int>(a.kind()) > static_cast<int>(msg::ALARM_AUTOPILOT)) return "unknown alarm kind";
  if (!std::isfinite(a.stamp())) return "non-finite alarm stamp";
  return {};
}

msg::VehicleProfile to_msg(const VehicleTiming& t, const std::string& drone_id, const std::string& autopilot,
                           double stamp) {
  msg::VehicleProfile p;
  p.drone_id(drone_id);
  p.autopilot(autopilot);
  p.takeoff_delay(t.takeoff_delay);
  p.climb_rate(t.climb_rate);
  p.acceleration(t.acceleration);
  p.landing_speed(t.landing_speed);
  p.landing_speed_low(t.landing_speed_low);
  p.landing_low_altitude(t.landing_low_altitude);
  p.landing_delay(t.landing_delay);
  p.arrival_delay(t.arrival_delay);
  p.source(t.source);
  p.stamp(stamp);
  return p;
}

VehicleTiming from_msg(const msg::VehicleProfile& p) {
  VehicleTiming t;
  t.takeoff_delay = p.takeoff_delay();
  t.climb_rate = p.climb_rate();
  t.acceleration = p.acceleration();
  t.landing_speed = p.landing_speed();
  t.landing_speed_low = p.landing_speed_low();
  t.landing_low_altitude = p.landing_low_altitude();
  t.landing_delay = p.landing_delay();
  t.arrival_delay = p.arrival_delay();
  t.source = p.source();
  return t;
}

std::string check(const msg::VehicleProfile& p) {
  if (p.drone_id().empty()) return "vehicle profile without a drone";
  for (const double v : {p.takeoff_delay(), p.climb_rate(), p.acceleration(), p.landing_speed(), p.landing_speed_low(),
                         p.landing_low_altitude(), p.landing_delay(), p.arrival_delay(), p.stamp()}) {
    if (!std::isfinite(v)) return "non-finite vehicle profile";
  }
  if (const std::string why = check(from_msg(p), "vehicle profile of " + p.drone_id()); !why.empty()) return why;
  return {};
}

std::string check(const msg::ConflictWarning& w) {
  if (w.drone_id().empty()) return "conflict warning without a drone";
  const auto& v = w.avoidance_velocity();
  const bool finite = std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()) &&
                      std::isfinite(w.stamp()) && std::isfinite(w.distance()) && std::isfinite(w.closest_distance()) &&
                      std::isfinite(w.time_to_closest());
  return finite ? std::string() : "non-finite conflict warning from " + w.drone_id();
}

msg::ActionStatus to_msg(const ActionReport& a, std::uint32_t plan_revision, double stamp) {
  msg::ActionStatus m;
  m.drone_id(a.drone);
  m.action_index(a.index);
  m.plan_revision(plan_revision);
  m.action_id(a.id);
  m.kind(to_msg(a.kind));
  m.state(to_msg(a.state));
  m.start_time(a.start);
  m.end_time(a.end);
  m.scheduled_start(a.scheduled_start);
  m.lateness(a.lateness);
  m.reason(a.reason);
  m.stamp(stamp);
  return m;
}

ActionReport from_msg(const msg::ActionStatus& m) {
  ActionReport a;
  a.drone = m.drone_id();
  a.index = m.action_index();
  a.id = m.action_id();
  a.kind = from_msg(m.kind());
  a.state = from_msg(m.state());
  a.start = m.start_time();
  a.end = m.end_time();
  a.scheduled_start = m.scheduled_start();
  a.lateness = m.lateness();
  a.reason = m.reason();
  return a;
}

msg::SchedulerStatus to_msg(const SchedulerReport& r, double stamp) {
  msg::SchedulerStatus m;
  m.drone_id(r.drone);
  m.plan_revision(r.revision);
  m.state(to_msg(r.state));
  m.current_action(static_cast<int32_t>(r.current_action));
  m.reason(r.reason);
  m.started_at(r.started_at);
  for (const auto& e : r.events) {
    msg::HeardEvent h;
    h.event_id(e.id);
    h.time(e.time);
    h.source(to_msg(e.source));
    m.events().push_back(h);
  }
  m.stamp(stamp);
  return m;
}

SchedulerReport from_msg(const msg::SchedulerStatus& m) {
  SchedulerReport r;
  r.drone = m.drone_id();
  r.revision = m.plan_revision();
  r.state = from_msg(m.state());
  r.current_action = m.current_action();
  r.reason = m.reason();
  r.started_at = m.started_at();
  for (const auto& h : m.events()) r.events.push_back({h.event_id(), h.time(), from_msg(h.source())});
  return r;
}

msg::DroneState to_msg(const VehicleState& s, const LocalFrame& frame) {
  msg::DroneState m;
  m.drone_id(s.drone_id);
  m.stamp(s.stamp);
  m.position(to_msg(s.position));
  m.geo(to_msg(frame.to_geo(s.position)));
  m.velocity(to_msg(s.velocity));
  m.attitude(to_msg(s.attitude));
  m.yaw(s.yaw);
  m.battery(s.battery);
  m.battery_low(s.battery_low);
  msg::GpsHealth gps;
  gps.fix(same_order<msg::GpsFix>(s.gps_fix));
  gps.satellites(static_cast<uint16_t>(s.satellites));
  gps.hdop(s.hdop);
  m.gps(gps);
  m.flight_state(to_msg(s.flight_state));
  m.setpoint_fresh(s.setpoint_fresh);
  m.role(to_msg(s.role));
  return m;
}

VehicleState from_msg(const msg::DroneState& m) {
  VehicleState s;
  s.drone_id = m.drone_id();
  s.stamp = m.stamp();
  s.position = from_msg(m.position());
  s.velocity = from_msg(m.velocity());
  s.attitude = from_msg(m.attitude());
  s.yaw = m.yaw();
  s.battery = m.battery();
  s.battery_low = m.battery_low();
  s.gps_fix = same_order<GpsFix>(m.gps().fix());
  s.satellites = m.gps().satellites();
  s.hdop = m.gps().hdop();
  s.flight_state = from_msg(m.flight_state());
  s.setpoint_fresh = m.setpoint_fresh();
  s.role = from_msg(m.role());
  return s;
}

std::string check(const msg::Plan& plan) {
  if (plan.drone_id().empty()) return "plan without drone id";
  if (!finite(plan.origin())) return "plan origin is not finite";
  for (const auto& a : plan.actions()) {
    if (static_cast<int>(a.kind()) > static_cast<int>(msg::ACTION_SHOOT)) return "unknown action kind";
    for (const auto& w : a.navigation().waypoints()) {
      if (!finite(w)) return "non-finite waypoint in action " + a.action_id();
    }
    for (const auto& w : a.shooting().rt_path()) {
      if (!finite(w)) return "non-finite RT point in action " + a.action_id();
    }
    if (!std::isfinite(a.run_up()) || a.run_up() < 0.0) return "bad run-up in action " + a.action_id();
  }
  const auto& safety = plan.safety();
  for (const auto& p : safety.landing_sites()) {
    if (!finite(p)) return "non-finite landing site";
  }
  for (const auto& p : safety.geofence()) {
    if (!finite(p)) return "non-finite geofence point";
  }
  for (const auto& z : safety.no_fly_zones()) {
    if (!std::isfinite(z.floor()) || std::isnan(z.ceiling())) return "non-finite no-fly zone";
    for (const auto& p : z.polygon()) {
      if (!finite(p)) return "non-finite no-fly zone";
    }
  }
  for (const double v : {safety.endurance(), safety.cruise_speed(), safety.margin()}) {
    if (!std::isfinite(v) || v < 0.0) return "bad flight budget in the safety map";
  }
  return {};
}

std::string check(const msg::SchedulerStatus& s) {
  if (s.drone_id().empty()) return "scheduler status without drone id";
  if (static_cast<int>(s.state()) > static_cast<int>(msg::SCHEDULER_EMERGENCY)) return "unknown scheduler state";
  if (std::isnan(s.started_at())) return "scheduler status of " + s.drone_id() + " with no start time";
  for (const auto& e : s.events()) {
    if (e.event_id().empty() || !std::isfinite(e.time()))
      return "scheduler status of " + s.drone_id() + " with a bad event";
  }
  return {};
}

std::string check(const msg::DroneState& s) {
  if (s.drone_id().empty()) return "state without drone id";
  if (!finite(s.position()) || !finite(s.velocity()) || !std::isfinite(s.yaw()) || !std::isfinite(s.stamp())) {
    return "non-finite state from " + s.drone_id();
  }
  if (static_cast<int>(s.flight_state()) > static_cast<int>(msg::FLIGHT_EMERGENCY)) return "unknown flight state";
  if (static_cast<int>(s.role()) > static_cast<int>(msg::ROLE_SHOOTING)) return "unknown avoidance role";
  return {};
}

std::string check(const msg::Event& e) {
  if (e.event_id().empty()) return "event without id";
  if (!std::isfinite(e.time())) return "event " + e.event_id() + " with non-finite time";
  return {};
}

std::string check(const msg::VelocitySetpoint& s) {
  if (!finite(s.velocity()) || !std::isfinite(s.yaw_rate())) return "non-finite velocity setpoint";
  const auto& r = s.reference();
  if (s.has_reference() && (!finite(r.position()) || !finite(r.velocity()) || !finite(r.acceleration())))
    return "non-finite trajectory reference";
  if (static_cast<int>(s.role()) > static_cast<int>(msg::ROLE_SHOOTING)) return "unknown avoidance role";
  return {};
}

std::string check(const msg::VehicleCommand& c) {
  if (!finite(c.target()) || !std::isfinite(c.yaw()) || !std::isfinite(c.speed())) return "non-finite vehicle command";
  if (static_cast<int>(c.kind()) > static_cast<int>(msg::VEHICLE_HOLD)) return "unknown vehicle command";
  return {};
}

std::string check(const msg::VehicleRefusal& r) {
  if (static_cast<int>(r.kind()) > static_cast<int>(msg::VEHICLE_HOLD)) return "unknown vehicle command";
  if (!std::isfinite(r.stamp())) return "non-finite stamp";
  return {};
}

std::string check(const msg::GimbalCommand& c) {
  if (!finite(c.rate())) return "non-finite gimbal rate";
  const auto& q = c.attitude();
  if (!std::isfinite(q.w()) || !std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z()))
    return "non-finite gimbal attitude";
  const double norm = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (std::abs(norm - 1.0) > 1e-3) return "gimbal attitude not a unit quaternion";
  return {};
}

std::string check(const msg::GimbalOverride& o) {
  if (!std::isfinite(o.pan_rate()) || !std::isfinite(o.tilt_rate())) return "non-finite gimbal rate by hand";
  if (!std::isfinite(o.zoom()) || o.zoom() < 1.0) return "zoom by hand below 1 (the widest) or not finite";
  return {};
}

std::string check(const msg::GimbalState& s) {
  const auto& q = s.attitude();
  if (!std::isfinite(q.w()) || !std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z()))
    return "non-finite gimbal attitude";
  return {};
}

std::string check(const msg::ExecutorCommand& c) {
  if (!std::isfinite(c.start_time())) return "non-finite start time";
  msg::Plan wrapper;
  wrapper.drone_id(c.drone_id());
  wrapper.origin(c.origin());
  wrapper.actions().push_back(c.planned_action());
  return check(wrapper);
}

}  // namespace cf::convert
