#include "dds_json.hpp"

namespace cf::cli {
namespace {

using nlohmann::json;
json v3(const msg::Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}
json geo(const msg::GeoPoint& g) {
  return {{"lat", g.lat()}, {"lon", g.lon()}, {"alt", g.alt()}};
}
json quat(const msg::Quaternion& q) {
  return json::array({q.w(), q.x(), q.y(), q.z()});
}
json geos(const std::vector<msg::GeoPoint>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back(geo(p));
  return a;
}
json params(const msg::ShotParams& p) {
  return {{"pan_s", p.pan_s()},
          {"tilt_s", p.tilt_s()},
          {"pan_e", p.pan_e()},
          {"tilt_e", p.tilt_e()},
          {"z_0", p.z_0()},
          {"z_s", p.z_s()},
          {"z_e", p.z_e()},
          {"x_s", p.x_s()},
          {"x_e", p.x_e()},
          {"y_0", p.y_0()},
          {"r_0", p.r_0()},
          {"azimuth_s", p.azimuth_s()},
          {"angular_speed", p.angular_speed()}};
}
json action(const msg::Action& a) {
  json j = {{"index", a.index()},
            {"action_id", a.action_id()},
            {"kind", static_cast<int>(a.kind())},
            {"planned_start", a.planned_start()},
            {"planned_end", a.planned_end()},
            {"navigation",
             {{"waypoints", geos(a.navigation().waypoints())},
              {"speed", a.navigation().speed()},
              {"has_yaw", a.navigation().has_yaw()},
              {"yaw_deg", a.navigation().yaw_deg()}}}};
  if (a.kind() == msg::ACTION_SHOOT) {
    const auto& s = a.shooting();
    j["shooting"] = {{"shot_id", s.shot_id()},
                     {"shot_type", static_cast<int>(s.shot_type())},
                     {"framing", static_cast<int>(s.framing())},
                     {"start_event", s.start_event()},
                     {"start_delay", s.start_delay()},
                     {"duration", s.duration()},
                     {"rt_path", geos(s.rt_path())},
                     {"rt_speed", s.rt_speed()},
                     {"rt_mode", static_cast<int>(s.rt_mode())},
                     {"rt_id", s.rt_id()},
                     {"rt_heading_deg", s.rt_heading_deg()},
                     {"st_type", static_cast<int>(s.st_type())},
                     {"st_id", s.st_id()},
                     {"params", params(s.params())}};
  }
  return j;
}

}  // namespace

json to_json(const msg::Plan& m) {
  json acts = json::array();
  for (const auto& a : m.actions()) acts.push_back(action(a));
  return {{"drone_id", m.drone_id()},
          {"mission_id", m.mission_id()},
          {"revision", m.revision()},
          {"origin", geo(m.origin())},
          {"actions", acts}};
}
json to_json(const msg::Event& m) {
  return {{"event_id", m.event_id()},
          {"mission_id", m.mission_id()},
          {"time", m.time()},
          {"source", static_cast<int>(m.source())}};
}
json to_json(const msg::EventRequest& m) {
  return {{"event_id", m.event_id()}, {"requester", m.requester()}, {"stamp", m.stamp()}};
}
json to_json(const msg::DroneState& m) {
  return {{"drone_id", m.drone_id()},
          {"stamp", m.stamp()},
          {"position", v3(m.position())},
          {"geo", geo(m.geo())},
          {"velocity", v3(m.velocity())},
          {"attitude", quat(m.attitude())},
          {"yaw", m.yaw()},
          {"battery", m.battery()},
          {"battery_low", m.battery_low()},
          {"gps",
           {{"fix", static_cast<int>(m.gps().fix())}, {"satellites", m.gps().satellites()}, {"hdop", m.gps().hdop()}}},
          {"flight_state", static_cast<int>(m.flight_state())},
          {"setpoint_fresh", m.setpoint_fresh()}};
}
json to_json(const msg::ActionStatus& m) {
  return {{"drone_id", m.drone_id()},
          {"action_index", m.action_index()},
          {"plan_revision", m.plan_revision()},
          {"action_id", m.action_id()},
          {"kind", static_cast<int>(m.kind())},
          {"state", static_cast<int>(m.state())},
          {"start_time", m.start_time()},
          {"end_time", m.end_time()},
          {"scheduled_start", m.scheduled_start()},
          {"lateness", m.lateness()},
          {"reason", m.reason()},
          {"stamp", m.stamp()}};
}
json to_json(const msg::SchedulerStatus& m) {
  return {{"drone_id", m.drone_id()},
          {"plan_revision", m.plan_revision()},
          {"state", static_cast<int>(m.state())},
          {"current_action", m.current_action()},
          {"reason", m.reason()},
          {"started_at", m.started_at()},
          {"events",
           [&] {
             json events = json::array();
             for (const auto& e : m.events()) events.push_back({{"id", e.event_id()}, {"time", e.time()}});
             return events;
           }()},
          {"stamp", m.stamp()}};
}
json to_json(const msg::CameraImage& m) {
  return {{"drone_id", m.drone_id()}, {"stamp", m.stamp()}, {"encoding", m.encoding()}, {"bytes", m.data().size()}};
}
json to_json(const msg::ImageDetections& m) {
  json blobs = json::array();
  for (const auto& b : m.blobs()) blobs.push_back({{"u", b.u()}, {"v", b.v()}, {"area", b.area()}, {"hue", b.hue()}});
  return {{"drone_id", m.drone_id()}, {"stamp", m.stamp()}, {"blobs", blobs}};
}
json to_json(const msg::MissionStatus& m) {
  json drones = json::array();
  for (const auto& d : m.drones()) {
    drones.push_back({{"drone_id", d.drone_id()},
                      {"scheduler", static_cast<int>(d.scheduler())},
                      {"actions_done", d.actions_done()},
                      {"actions_total", d.actions_total()},
                      {"landed", d.landed()}});
  }
  return {{"mission_id", m.mission_id()},
          {"state", static_cast<int>(m.state())},
          {"stamp", m.stamp()},
          {"drones", drones},
          {"message", m.message()}};
}
json to_json(const msg::MissionLog& m) {
  return {{"mission_id", m.mission_id()},
          {"revision", m.revision()},
          {"stamp", m.stamp()},
          {"document", json::parse(m.document(), nullptr, false)}};
}
json to_json(const msg::DroneTruth& m) {
  return {{"drone_id", m.drone_id()},
          {"stamp", m.stamp()},
          {"position", v3(m.position())},
          {"velocity", v3(m.velocity())},
          {"acceleration", v3(m.acceleration())},
          {"yaw", m.yaw()},
          {"battery", m.battery()},
          {"flight_state", static_cast<int>(m.flight_state())},
          {"camera", quat(m.camera())},
          {"gimbal_rate", v3(m.gimbal_rate())},
          {"recording", m.recording()}};
}
json to_json(const msg::TargetTruth& m) {
  return {{"target_id", m.target_id()},
          {"stamp", m.stamp()},
          {"position", v3(m.position())},
          {"velocity", v3(m.velocity())}};
}
json to_json(const msg::Alarm& m) {
  return {{"source", m.source()},
          {"kind", static_cast<int>(m.kind())},
          {"target_drone", m.target_drone()},
          {"message", m.message()},
          {"stamp", m.stamp()}};
}
json to_json(const msg::TargetMeasurement& m) {
  return {{"target_id", m.target_id()},
          {"seq", m.seq()},
          {"stamp", m.stamp()},
          {"geo", geo(m.geo())},
          {"position", v3(m.position())},
          {"sigma", m.sigma()},
          {"velocity", m.has_velocity() ? v3(m.velocity()) : json()},
          {"velocity_sigma", m.velocity_sigma()}};
}
json to_json(const msg::TargetEstimate& m) {
  json cov = json::array();
  for (const auto& row : m.covariance()) cov.push_back(json(std::vector<double>(row.begin(), row.end())));
  return {{"target_id", m.target_id()},
          {"stamp", m.stamp()},
          {"position", v3(m.position())},
          {"velocity", v3(m.velocity())},
          {"covariance", cov},
          {"stale", m.stale()},
          {"estimator_drone", m.estimator_drone()}};
}
json to_json(const msg::ConflictWarning& m) {
  return {{"drone_id", m.drone_id()},
          {"other_drone", m.other_drone()},
          {"active", m.active()},
          {"enforced", m.enforced()},
          {"time_to_closest", m.time_to_closest()},
          {"closest_distance", m.closest_distance()},
          {"distance", m.distance()},
          {"neighbours", m.neighbours()},
          {"avoidance_velocity", v3(m.avoidance_velocity())},
          {"stamp", m.stamp()}};
}
json to_json(const msg::CameraState& m) {
  return {{"drone_id", m.drone_id()}, {"recording", m.recording()},
          {"zoom", m.zoom()},         {"autofocus", m.autofocus()},
          {"iso", m.iso()},           {"white_balance", static_cast<int>(m.white_balance())},
          {"shot_id", m.shot_id()},   {"recording_since", m.recording_since()},
          {"problem", m.problem()},   {"stamp", m.stamp()}};
}
json to_json(const msg::CameraCommand& m) {
  return {{"drone_id", m.drone_id()}, {"recording", m.recording()},
          {"zoom", m.zoom()},         {"autofocus", m.autofocus()},
          {"iso", m.iso()},           {"white_balance", static_cast<int>(m.white_balance())},
          {"shot_id", m.shot_id()},   {"stamp", m.stamp()}};
}
json to_json(const msg::VehicleCommand& m) {
  return {{"drone_id", m.drone_id()}, {"seq", m.seq()}, {"kind", static_cast<int>(m.kind())},
          {"target", v3(m.target())}, {"yaw", m.yaw()}, {"speed", m.speed()},
          {"stamp", m.stamp()}};
}
json to_json(const msg::VehicleRefusal& m) {
  return {{"drone_id", m.drone_id()},
          {"command_seq", m.command_seq()},
          {"kind", static_cast<int>(m.kind())},
          {"reason", m.reason()},
          {"stamp", m.stamp()}};
}
json to_json(const msg::VelocitySetpoint& m) {
  json j = {{"drone_id", m.drone_id()},
            {"seq", m.seq()},
            {"velocity", v3(m.velocity())},
            {"yaw_rate", m.yaw_rate()},
            {"stamp", m.stamp()}};
  if (m.has_reference()) {
    j["reference"] = {{"position", v3(m.reference().position())},
                      {"velocity", v3(m.reference().velocity())},
                      {"acceleration", v3(m.reference().acceleration())}};
  }
  return j;
}
json to_json(const msg::VehicleProfile& m) {
  return {{"drone_id", m.drone_id()},
          {"autopilot", m.autopilot()},
          {"takeoff_delay", m.takeoff_delay()},
          {"climb_rate", m.climb_rate()},
          {"acceleration", m.acceleration()},
          {"landing_speed", m.landing_speed()},
          {"landing_speed_low", m.landing_speed_low()},
          {"landing_low_altitude", m.landing_low_altitude()},
          {"landing_delay", m.landing_delay()},
          {"arrival_delay", m.arrival_delay()},
          {"source", m.source()},
          {"stamp", m.stamp()}};
}
json to_json(const msg::ExecutorCommand& m) {
  return {{"drone_id", m.drone_id()},
          {"seq", m.seq()},
          {"kind", static_cast<int>(m.kind())},
          {"action", action(m.planned_action())},
          {"origin", geo(m.origin())},
          {"start_time", m.start_time()},
          {"stamp", m.stamp()}};
}
json to_json(const msg::ExecutorStatus& m) {
  return {{"drone_id", m.drone_id()},
          {"command_seq", m.command_seq()},
          {"action_index", m.action_index()},
          {"state", static_cast<int>(m.state())},
          {"start_time", m.start_time()},
          {"end_time", m.end_time()},
          {"reason", m.reason()},
          {"stamp", m.stamp()}};
}
json to_json(const msg::GimbalCommand& m) {
  return {{"drone_id", m.drone_id()}, {"rate", v3(m.rate())}, {"attitude", quat(m.attitude())}, {"stamp", m.stamp()}};
}
json to_json(const msg::GimbalState& m) {
  return {{"drone_id", m.drone_id()}, {"stamp", m.stamp()},   {"attitude", quat(m.attitude())},
          {"joints", v3(m.joints())}, {"rate", v3(m.rate())}, {"at_limit", m.at_limit()}};
}

json to_json(const msg::GimbalOverride& m) {
  return {{"drone_id", m.drone_id()}, {"taken", m.taken()},
          {"pan_rate", m.pan_rate()}, {"tilt_rate", m.tilt_rate()},
          {"zoom", m.zoom()},         {"autofocus", m.autofocus()},
          {"who", m.who()},           {"stamp", m.stamp()}};
}

json to_json(const msg::MissionEdit& m) {
  return {{"mission_id", m.mission_id()},
          {"kind", m.kind() == msg::EDIT_TAKE_OUT_DRONE ? "take-out-drone" : "take-out-shot"},
          {"id", m.id()},
          {"requester", m.requester()},
          {"stamp", m.stamp()}};
}

}  // namespace cf::cli
