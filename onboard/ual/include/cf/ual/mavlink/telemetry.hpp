#pragma once
// What the autopilot's telemetry says, gathered from its messages into the vehicle layer's terms: the
// position in the mission's frame, velocity and attitude in ENU, battery, GPS health, armed, mode and
// landed state, home. It measures where the autopilot's own local origin lies in the mission's frame
// (LOCAL_POSITION_NED against GLOBAL_POSITION_INT of the same moment, the latter through the mission
// origin with GeographicLib): local setpoints are in that frame, and the autopilot chose its origin
// itself (where its EKF started), never the mission's. The position is then the local one through that
// origin (floats, where the global one has centimetre steps), or the global one while there is none;
// its stamp is when the autopilot took it (its boot clock mapped to the mission clock), not when it
// arrived.
#include <deque>
#include <optional>
#include <string>

#include "cf/common/geodesy.hpp"
#include "cf/common/mavlink/autopilot_modes.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/common/mavlink/protocol.hpp"
#include "cf/common/mission/plan.hpp"

namespace cf::ual {

struct AutopilotStatus {
  bool heard = false;  // a HEARTBEAT came
  std::optional<mavlink::Autopilot> autopilot;
  std::uint32_t custom_mode = 0;  // from HEARTBEAT, or CURRENT_MODE where the autopilot streams it
  bool armed = false;
  std::uint8_t system_status = 0;
  double last_heartbeat = -1e9;
  mavlink::LandedState landed = mavlink::LandedState::Undefined;
  // Its pre-arm checks as SYS_STATUS reports them (nothing where it does not say), and its EKF's flags
  // (EKF_STATUS_REPORT, ArduPilot's).
  std::optional<bool> prearm_ok;
  std::optional<std::uint16_t> ekf_flags;
  int battery_charge_state = 0;  // BATTERY_STATUS's MAV_BATTERY_CHARGE_STATE (0: not reported)
};

struct TimedText {
  std::string text;
  double time = 0.0;  // mission time it came
};

class Telemetry {
 public:
  void set_origin(const GeoPoint& origin) { frame_.emplace(origin); }
  [[nodiscard]] bool has_origin() const { return frame_.has_value(); }
  // Reads one message of the autopilot's; true when it brought a new position (a state to publish).
  bool on_message(const mavlink::Message& m, double now);

  [[nodiscard]] const AutopilotStatus& status() const { return status_; }
  // The autopilot's position, attitude and health; the flight state is the vehicle layer's to decide.
  [[nodiscard]] const VehicleState& state() const { return state_; }
  [[nodiscard]] bool has_position() const { return has_position_; }
  // The mission-frame (ENU) position of the autopilot's local origin, once both positions came.
  [[nodiscard]] std::optional<Vec3> local_origin() const { return local_origin_; }
  [[nodiscard]] std::optional<Vec3> home() const { return home_; }
  // Position (ENU, mission frame) <-> the autopilot's local NED.
  [[nodiscard]] std::optional<Vec3> to_local_ned(const Vec3& enu) const;
  [[nodiscard]] std::optional<GeoPoint> to_geo(const Vec3& enu) const;
  // The last STATUSTEXT, for a refusal's log line, and the last one about its pre-arm checks.
  [[nodiscard]] const std::string& last_text() const { return last_text_; }
  [[nodiscard]] const std::string& last_prearm_text() const { return last_prearm_text_; }
  [[nodiscard]] std::uint64_t texts() const { return texts_; }  // notices read so far (texts, events)
  // Its latest words but debug ones (a failsafe says why there, often in more than one, and ArduPilot
  // tells a fence breach as information), oldest first.
  [[nodiscard]] const std::deque<TimedText>& last_words() const { return last_words_; }
  // Where its notices go besides the log: a STATUSTEXT (its pre-arm words known by their prefixes), and
  // PX4's events in words (its pre-arm words are its arming checks'; one said before the layer listened,
  // asked for again, is no word of the moment's).
  void set_text(const std::string& text, int severity, double now);
  void set_event_text(const std::string& text, int severity, bool arming_check, bool said_now, double now);

 private:
  void on_local_position(const mavlink::Message& m);
  void note(const std::string& text, int severity, bool said_now, double now);
  // The mission time a sample was taken at, from its time_boot_ms (s) and when it arrived.
  double sample_time(double boot, double now);
  std::optional<LocalFrame> frame_;
  AutopilotStatus status_;
  VehicleState state_;
  bool has_position_ = false;
  std::optional<Vec3> local_ned_;  // the latest LOCAL_POSITION_NED
  Vec3 local_velocity_ned_ = Vec3::Zero();
  double local_time_ms_ = 0.0;
  std::optional<Vec3> local_origin_;
  std::optional<Vec3> home_;
  std::string last_text_;
  std::string last_prearm_text_;
  std::deque<TimedText> last_words_;
  std::uint64_t texts_ = 0;
  std::optional<double> boot_offset_;  // mission time minus the autopilot's boot time, s
  double last_sample_ = 0.0;
};

}  // namespace cf::ual
