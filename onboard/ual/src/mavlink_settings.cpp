#include "mavlink_settings.hpp"

#include "cf/components/mavlink_port.hpp"
#include "timing_settings.hpp"

namespace cf::ual {

namespace {

// A MAVLink id (1 to 255: 0 is the broadcast address) or an error naming its key.
Result<std::uint8_t> id_of(ConfigReader& r, const std::string& key) {
  const int v = r.get<int>(key);
  if (v < 1 || v > 255) return make_error(key + ": " + std::to_string(v) + " (a MAVLink id is 1 to 255)");
  return static_cast<std::uint8_t>(v);
}

}  // namespace

Result<MavlinkBackendSettings> read_mavlink_settings(const Config& config) {
  ConfigReader r(config);
  MavlinkBackendSettings out;
  MavlinkSettings& m = out.vehicle;
  PayloadSettings& ps = out.payload;
  out.url = r.get<std::string>("ual.mavlink.url");
  const auto autopilot = r.get<std::string>("ual.mavlink.autopilot");
  m.link_timeout = r.get<double>("ual.mavlink.link_timeout");
  m.heartbeat_timeout = r.get<double>("ual.mavlink.heartbeat_timeout");
  m.ready_timeout = r.get<double>("ual.mavlink.ready_timeout");
  m.arming_grace = r.get<double>("ual.mavlink.arming_grace");
  m.setpoint_rate = r.get<double>("ual.mavlink.setpoint_rate");
  m.offboard_prestream = r.get<double>("ual.mavlink.offboard_prestream");
  m.telemetry_rate = r.get<double>("ual.mavlink.telemetry_rate");
  m.commands.timeout = r.get<double>("ual.mavlink.command_timeout");
  m.commands.retries = r.get<int>("ual.mavlink.command_retries");
  m.require_fence = r.get<bool>("ual.mavlink.require_fence");
  out.px4_events = r.get<std::string>("ual.mavlink.px4_events");
  m.drag.enabled = r.get<bool>("ual.mavlink.drag_compensation.enabled");
  m.drag.learning_rate = r.get<double>("ual.mavlink.drag_compensation.learning_rate");
  m.drag.max_gain = r.get<double>("ual.mavlink.drag_compensation.max_gain");
  m.disagreement.enabled = r.get<bool>("ual.mavlink.estimate_disagreement.enabled");
  m.disagreement.time_constant = r.get<double>("ual.mavlink.estimate_disagreement.time_constant");
  m.disagreement.max_speed = r.get<double>("ual.mavlink.estimate_disagreement.max_speed");
  out.fence_full_height = r.get<double>("ual.mavlink.fence_full_height");
  const auto key = r.get<std::string>("ual.mavlink.signing_key");
  ps.max_zoom = r.get<double>("ual.mavlink.camera_max_zoom");
  ps.stops.pan_limit = deg2rad(r.get<double>("ual.mavlink.gimbal.pan_limit_deg"));
  ps.stops.tilt_min = deg2rad(r.get<double>("ual.mavlink.gimbal.tilt_min_deg"));
  ps.stops.tilt_max = deg2rad(r.get<double>("ual.mavlink.gimbal.tilt_max_deg"));
  ps.stops.roll_limit = deg2rad(r.get<double>("ual.mavlink.gimbal.roll_limit_deg"));
  const auto system = id_of(r, "ual.mavlink.system_id");
  const auto component = id_of(r, "ual.mavlink.component_id");
  const int autopilot_system = r.get<int>("ual.mavlink.autopilot_system_id");
  const auto autopilot_component = id_of(r, "ual.mavlink.autopilot_component_id");
  const int gimbal = r.get<int>("ual.mavlink.gimbal_component_id");
  const auto camera = id_of(r, "ual.mavlink.camera_component_id");
  if (auto st = r.status(); !st) return st.error();
  for (const auto* id : {&system, &component, &autopilot_component, &camera}) {
    if (!*id) return id->error();
  }
  if (autopilot_system < 0 || autopilot_system > 255)
    return make_error("ual.mavlink.autopilot_system_id: " + std::to_string(autopilot_system) +
                      " (0: the first autopilot heard, or its MAVLink id, 1 to 255)");
  if (gimbal < 0 || gimbal > 255)
    return make_error("ual.mavlink.gimbal_component_id: " + std::to_string(gimbal) +
                      " (0: whichever component of the autopilot's reports the gimbal, or 1 to 255)");
  m.system_id = *system, m.component_id = *component;
  if (autopilot_system > 0) m.autopilot_system_id = static_cast<std::uint8_t>(autopilot_system);
  m.autopilot_component_id = *autopilot_component;
  ps.system_id = m.system_id, ps.component_id = m.component_id;
  ps.autopilot_system_id = m.autopilot_system_id, ps.autopilot_component_id = m.autopilot_component_id;
  if (gimbal > 0) ps.gimbal_component_id = static_cast<std::uint8_t>(gimbal);
  ps.camera_component_id = *camera;
  if (autopilot == "px4") {
    m.autopilot = mavlink::Autopilot::Px4;
  } else if (autopilot == "ardupilot") {
    m.autopilot = mavlink::Autopilot::ArduPilot;
  } else if (autopilot != "auto") {
    return make_error("ual.mavlink.autopilot: '" + autopilot + "' (expected auto, px4 or ardupilot)");
  }
  if (m.setpoint_rate < 20.0 || m.setpoint_rate > 200.0) {
    return make_error("ual.mavlink.setpoint_rate: " + std::to_string(m.setpoint_rate) +
                      " Hz (from 20: PX4 and ArduPilot fly on setpoints at 20 Hz or more, to 200)");
  }
  if (m.telemetry_rate <= 0.0 || m.telemetry_rate > 200.0)
    return make_error("ual.mavlink.telemetry_rate: " + std::to_string(m.telemetry_rate) + " Hz (above 0, to 200)");
  if (m.link_timeout < 0.2)
    return make_error("ual.mavlink.link_timeout: below 0.2 s (position comes at the telemetry rate)");
  if (m.heartbeat_timeout < 1.5)
    return make_error("ual.mavlink.heartbeat_timeout: below 1.5 s (PX4 sends a heartbeat once a second)");
  if (m.ready_timeout < 0.0 || m.arming_grace < 0.0)
    return make_error("ual.mavlink.ready_timeout and ual.mavlink.arming_grace must be 0 or more");
  if (m.commands.timeout <= 0.0 || m.commands.retries < 0)
    return make_error("ual.mavlink.command_timeout must be above 0 and ual.mavlink.command_retries 0 or more");
  if (ps.max_zoom < 1.0) return make_error("ual.mavlink.camera_max_zoom: below 1 (1 is a lens without zoom)");
  if (m.drag.learning_rate < 0.0 || m.drag.max_gain < 0.0)
    return make_error("ual.mavlink.drag_compensation: learning_rate and max_gain must be 0 or more");
  if (m.disagreement.time_constant <= 0.0 || m.disagreement.max_speed < 0.0)
    return make_error("ual.mavlink.estimate_disagreement: time_constant above 0, max_speed 0 or more");
  m.commands.target_system = m.autopilot_system_id.value_or(1);
  ps.commands = m.commands;
  auto px4 = read_vehicle_timing(config, "px4");
  if (!px4) return px4.error();
  auto ardupilot = read_vehicle_timing(config, "ardupilot");
  if (!ardupilot) return ardupilot.error();
  m.px4_timing = *px4;
  m.ardupilot_timing = *ardupilot;
  auto parsed_key = parse_signing_key(key, "ual.mavlink.signing_key");
  if (!parsed_key) return parsed_key.error();
  out.signing_key = *parsed_key;
  return out;
}

}  // namespace cf::ual
