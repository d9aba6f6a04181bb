#pragma once
// A simulated drone served as a MAVLink autopilot (simulator.mavlink): what a companion
// computer sees of a PX4 or an ArduPilot Copter on its telemetry port, with the behaviours cinefleet must
// cope with:
//  - PX4: OFFBOARD refused unless setpoints are streaming (one within the last 0.5 s); in OFFBOARD, no
//    setpoint for COM_OF_LOSS_T -> the failsafe holds (AUTO.LOITER) and says so; NAV_TAKEOFF to an
//    altitude above mean sea level; AUTO.TAKEOFF -> AUTO.LOITER once there.
//  - ArduPilot: NAV_TAKEOFF only armed and in GUIDED, to an altitude above home; a velocity target older
//    than GUID_TIMEOUT stops the drone (it holds, still in GUIDED); position targets are held.
//  - both: a gimbal manager taking angular velocities from its primary controller only (set with
//    DO_GIMBAL_MANAGER_CONFIGURE), a gimbal device reporting its attitude, a camera component (video,
//    zoom, focus); a fence taken with the mission protocol (MISSION_COUNT, MISSION_REQUEST_INT,
//    MISSION_ITEM_INT, MISSION_ACK) and enforced (out of it, it holds, whatever it is told); arming
//    refused without a GPS fix or while its pre-arm checks fail (a fault); telemetry at the rates asked with
//    SET_MESSAGE_INTERVAL (1 Hz before); a local NED origin of its own (where it booted), not the mission's; frames for
//    another system ignored.
// Pure logic over the SimDrone: frames in, frames out through the sink, on the mission clock.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/geodesy.hpp"
#include "cf/common/mavlink/autopilot_modes.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/common/mavlink/protocol.hpp"
#include "cf/simulator/gimbal_manager.hpp"
#include "cf/simulator/world.hpp"

namespace cf::sim {

struct MavlinkServerSettings {
  mavlink::Autopilot dialect = mavlink::Autopilot::Px4;
  std::uint8_t system_id = 1;
  std::uint8_t component_id = mavlink::kCompIdAutopilot1;
  double offboard_loss_timeout = 1.0;  // PX4 COM_OF_LOSS_T, s
  double guided_timeout = 3.0;         // ArduPilot GUID_TIMEOUT, s
  double position_gain = 1.2;          // 1/s, its position controller on a position target
  double camera_max_zoom = 8.0;        // the simulated lens: zoom range 1 to this
  bool reject_fence = false;           // a fault: it refuses any fence (MAV_MISSION_DENIED)
  double battery_low = 0.15;           // charge its battery failsafe calls low (PX4's BAT_LOW_THR)
  bool camera = true;                  // a camera component on the link (none: its commands go unanswered)
  // s it was switched on before the mission began: its GPS fix and EKF position (ArduPilot's take 40 s)
  // are behind it when this is longer.
  double booted_before = 60.0;
};

class MavlinkVehicleServer {
 public:
  MavlinkVehicleServer(SimDrone& drone, const LocalFrame& frame, const MavlinkServerSettings& settings,
                       mavlink::FrameSink sink);
  void on_frame(const mavlink::Frame& frame, double now);
  // Streams what is due and applies the failsafes; call at the physics' rate or the state rate.
  void update(double now);

  [[nodiscard]] mavlink::FlightMode mode() const { return mode_; }
  // The fence it accepted: polygons (inclusion or not) of WGS-84 vertices.
  struct FencePolygon {
    bool inclusion = true;
    std::vector<GeoPoint> vertices;
  };
  [[nodiscard]] const std::vector<FencePolygon>& fence() const { return fence_; }
  [[nodiscard]] std::uint64_t ignored() const { return ignored_; }
  [[nodiscard]] std::uint64_t setpoints() const { return setpoints_; }
  // Frames not passed, either way, while an injected link cut lasts.
  [[nodiscard]] std::uint64_t cut() const { return cut_; }

 private:
  struct Target {
    bool has_position = false;
    Vec3 position = Vec3::Zero();  // mission ENU
    Vec3 velocity = Vec3::Zero();
    bool has_yaw = false;
    double yaw = 0.0;
    double yaw_rate = 0.0;
    double at = -1e9;
  };
  void send(const mavlink::Frame& frame, std::uint8_t component = 0);  // 0: the autopilot's
  void send_message(std::string_view name, std::initializer_list<mavlink::FieldValue> fields);
  void on_command(const mavlink::Message& m, double now);
  mavlink::CommandResult command_result(const mavlink::Message& m, double now);
  mavlink::CommandResult camera_result(const mavlink::Message& m, double now);
  void on_gimbal(const mavlink::Message& m, double now);
  void steer_gimbal(double now);
  void on_fence_count(const mavlink::Message& m);
  void on_fence_item(const mavlink::Message& m);
  void on_param_read(const mavlink::Message& m);
  void request_fence_item(std::uint16_t seq, const mavlink::Message& from);
  void answer_fence(std::uint8_t result, const mavlink::Message& from);
  mavlink::CommandResult arm(bool on, double now);
  mavlink::CommandResult take_off(double param7, double now);
  mavlink::CommandResult set_mode(std::uint32_t custom, double now);
  void on_setpoint(const mavlink::Message& m, double now);
  void fly_target(double now);
  // A position target at `position`, the present heading kept: how ArduPilot's GUIDED holds.
  void hold_target_at(const Vec3& position, double now);
  void failsafes(double now);
  void watch_link(double now);  // an injected link cut begins or ends
  [[nodiscard]] bool breaches_fence() const;
  void stream(double now);
  void send_telemetry(std::uint32_t message, const VehicleState& sensed, double now);
  void status_text(std::uint8_t severity, const std::string& text);
  void enter(mavlink::FlightMode mode, double now);
  [[nodiscard]] bool has_gps_fix(double now) const;
  // What its pre-arm checks would say now, if they fail (in its own words).
  [[nodiscard]] std::optional<std::string> prearm_failure(double now) const;
  void report_prearm(double now);
  [[nodiscard]] bool has_position(double now) const;  // its EKF's, from the GPS

  SimDrone& drone_;
  const LocalFrame& frame_;
  MavlinkServerSettings s_;
  mavlink::FrameSink sink_;
  Vec3 local_origin_;  // ENU of where it booted: its LOCAL_POSITION_NED's origin
  Vec3 home_;
  mavlink::FlightMode mode_ = mavlink::FlightMode::Hold;
  Target target_;
  double boot_ = 0.0;
  bool booted_ = false;
  std::map<std::uint32_t, double> period_;  // s by message id
  std::map<std::uint32_t, double> last_sent_;
  std::optional<std::pair<std::uint8_t, std::uint8_t>> gimbal_primary_;  // system, component
  SimGimbalManager gimbal_manager_;
  std::vector<FencePolygon> fence_;
  bool breached_ = false;
  struct FenceItem {
    bool inclusion;
    int vertex_count;
    GeoPoint vertex;
  };
  std::optional<std::uint16_t> fence_count_;  // an upload in progress: the items it was told of
  std::vector<FenceItem> fence_items_;
  bool fence_int_items_ = false;
  double last_prearm_report_ = -1e9;  // the upload has sent MISSION_ITEM_INT (PX4 then asks with the INT request)
  std::uint64_t ignored_ = 0;
  std::uint64_t setpoints_ = 0;
  bool link_cut_ = false;
  std::uint64_t cut_ = 0;
};

}  // namespace cf::sim
