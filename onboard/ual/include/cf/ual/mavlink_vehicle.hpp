#pragma once
// The vehicle layer's MAVLink backend: a PX4 or ArduPilot autopilot flown through MAVLink 2.
// Pure logic: frames in (on_frame), frames out (the sink), the mission clock passed in; the component
// owns the link.
//
// How each call is flown:
//  - take-off: waits until the autopilot is ready to arm (arming_readiness.hpp), up to `ready_timeout`
//    (then it is asked once all the same, so that a refusal comes in its own words); then PX4 arm, then NAV_TAKEOFF to
//    the altitude above mean sea level; ArduPilot GUIDED, arm, then NAV_TAKEOFF to the altitude above home. Each step
//    waits for the previous one's acceptance; an arming refused within `arming_grace` of the autopilot looking ready is
//    tried again (its checks settle), any other refusal ends the sequence and is logged with the autopilot's result and
//    its last notice.
//  - velocity, go-to and hold: setpoints streamed at `setpoint_rate` in the autopilot's local NED
//    (SET_POSITION_TARGET_LOCAL_NED): velocities, or where a shot's reference comes with them its
//    position, velocity and acceleration together (the autopilot's position controller tracks it with
//    its own feed-forward, tighter than a velocity loop closed over the link); a go-to as a point that moves to the
//    target at the speed asked, with its velocity as feed-forward (the autopilot's own go-to would fly at its own
//    speed); a hold as the point where it began. PX4 is switched to OFFBOARD once it has streamed
//    `offboard_prestream` (PX4 refuses the switch otherwise), ArduPilot flies them in GUIDED.
//  - land: the autopilot's land mode.
//  - the fence (set_fence): uploaded with the mission protocol while on the ground; a take-off waits for
//    the autopilot's answer and, when it refused the fence, is refused (`require_fence`).
// The autopilot is the first one heard (a HEARTBEAT from its component) unless its system id is set.
// Its mode is read from its heartbeats and, where it streams it, CURRENT_MODE (PX4 sends heartbeats once
// a second only). The autopilot leaving the mode cinefleet put it in while flying (a failsafe, a pilot's
// switch), or its link falling silent (no frame for `link_timeout`, no heartbeat for `heartbeat_timeout`),
// puts the layer in emergency. A mode taken while the link was up is the pilot's or a failsafe's for
// good: the layer stays in emergency. After the link was lost (the autopilot's offboard-loss failsafe is
// expected then) the layer forgets what it flew, and once the heartbeat and the state are back it
// reports the autopilot's state again, so the drone's emergency procedure can fly (docs/autopilots.md).
#include <deque>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "cf/common/mavlink/autopilot_modes.hpp"
#include "cf/common/mission/vehicle_timing.hpp"
#include "cf/ual/mavlink/command_sender.hpp"
#include "cf/ual/mavlink/drag_compensation.hpp"
#include "cf/ual/mavlink/estimate_disagreement.hpp"
#include "cf/ual/mavlink/fence_upload.hpp"
#include "cf/ual/mavlink/px4_events.hpp"
#include "cf/ual/mavlink/telemetry.hpp"
#include "cf/ual/vehicle.hpp"

namespace cf::ual {

struct MavlinkSettings {
  std::uint8_t system_id = 191;  // ours: a companion computer
  std::uint8_t component_id = mavlink::kCompIdOnboardComputer;
  std::optional<std::uint8_t> autopilot_system_id;  // nothing: the first autopilot heard
  std::uint8_t autopilot_component_id = mavlink::kCompIdAutopilot1;
  std::optional<mavlink::Autopilot> autopilot;  // nothing: from its HEARTBEAT
  double link_timeout = 1.0;                    // s without any frame of the autopilot's
  double heartbeat_timeout = 3.5;               // s without its heartbeat (PX4 sends one a second)
  double ready_timeout = 90.0;                  // s a take-off waits for the autopilot to be ready to arm
  double arming_grace = 10.0;                   // s after it looks ready in which a refused arming is retried
  double arming_retry = 2.0;                    // s between those tries
  double setpoint_rate = 30.0;
  double offboard_prestream = 0.3;
  double telemetry_rate = 50.0;
  double takeoff_tolerance = 0.3;  // m below the take-off altitude that counts as there
  bool require_fence = true;       // no take-off until the autopilot has accepted the mission's fence
  CommandSettings commands;
  // How each autopilot takes off, lands and speeds up (a go-to's acceleration is its).
  VehicleTiming px4_timing;
  VehicleTiming ardupilot_timing;
  DragCompensationSettings drag;
  EstimateDisagreementSettings disagreement;
};

struct MavlinkCounters {
  std::uint64_t from_others = 0;  // frames of another system than the autopilot's (once known), ignored
  std::uint64_t setpoints = 0;
  std::uint64_t refusals = 0;
  std::uint64_t arming_retries = 0;  // arming refused while the autopilot's checks settled, tried again
  std::uint64_t mode_losses = 0;     // the autopilot left cinefleet's mode on its own
  std::uint64_t events = 0;          // PX4's EVENT messages read
  std::uint64_t events_untold = 0;   // of which the metadata had no words for (or there was none)
};

class MavlinkVehicle final : public Vehicle {
 public:
  MavlinkVehicle(const VehicleSettings& vehicle, const MavlinkSettings& settings, FrameSink sink);

  void set_origin(const GeoPoint& origin) { telemetry_.set_origin(origin); }
  // PX4's events metadata, to read its EVENT messages in words (without it they are logged by their id).
  void set_event_words(std::shared_ptr<const Px4Events> events) {
    events_ = std::move(events);
    takeoff_modes_ = events_ ? events_->mode_group("takeoff") : std::nullopt;
  }
  // The fence the autopilot is to enforce (an empty one clears its own): uploaded while on the ground,
  // before the next take-off.
  void set_fence(const std::vector<FencePolygon>& polygons);
  enum class FenceState { None, Pending, Uploading, Accepted, Rejected };
  [[nodiscard]] FenceState fence_state() const { return fence_state_; }
  // A frame from the link. Returns the state to publish when it brought a new position.
  std::optional<VehicleState> on_frame(const mavlink::Frame& frame, double now);
  // Heartbeat, setpoint stream, command retries, link watchdog: call at `setpoint_rate`.
  void update(double now);

  [[nodiscard]] const Telemetry& telemetry() const { return telemetry_; }
  [[nodiscard]] const DragCompensation& drag() const { return drag_; }
  [[nodiscard]] const EstimateDisagreement& disagreement() const { return disagreement_; }
  // The autopilot's system id: set, or found from its heartbeat (nothing until then).
  [[nodiscard]] std::optional<std::uint8_t> autopilot_system() const { return s_.autopilot_system_id; }
  // The figures of the autopilot it flies, once it knows which.
  [[nodiscard]] std::optional<VehicleTiming> timing() const;
  [[nodiscard]] const MavlinkCounters& counters() const { return counters_; }
  [[nodiscard]] std::optional<mavlink::Autopilot> autopilot() const;
  // Why the last command sequence ended early ("autopilot refused ARM: MAV_RESULT_DENIED (2) ...").
  [[nodiscard]] const std::string& last_refusal() const { return last_refusal_; }

 protected:
  void backend_arm() override;
  void backend_take_off(double altitude) override;
  void backend_land() override;
  void backend_go_to(const Vec3& target, double yaw, double speed) override;
  void backend_velocity(const Vec3& velocity, double yaw_rate,
                        const std::optional<TrajectoryTarget>& reference) override;
  void backend_lost() override;
  [[nodiscard]] std::string backend_description() const override;
  void backend_hold() override;

 private:
  struct Step {
    std::uint16_t command;
    std::array<float, 7> params;
    std::string what;
  };
  enum class Stream { None, Velocity, Point };
  void send(const mavlink::Frame& frame);
  void discover(const mavlink::Frame& frame);
  void on_connected(double now);
  void watch_link(double now);
  void move_point(double dt);
  // The velocity the stream asks for now (a reference's, or the go-to point's), if it moves.
  [[nodiscard]] std::optional<Vec3> streamed_velocity() const;
  void run_steps(double now);
  // Whether a take-off's arming may go now: the autopilot ready and no retry pending; refuses the take-off
  // when it waited too long.
  bool arming_may_go(double now);
  void on_step_done(const Step& step, std::optional<mavlink::CommandResult> r);
  [[nodiscard]] bool taking_off() const;
  void refused(const std::string& what, std::optional<mavlink::CommandResult> result);
  void refuse(const std::string& why);
  void upload_fence(double now);
  void request_mode(mavlink::FlightMode mode, double now);
  void stream_setpoint(double now);
  void watch_mode(double now);
  // The autopilot's battery failsafe level reached in flight: told once, until it clears.
  void watch_battery(double now);
  void on_event(const mavlink::Message& m, double now);
  void follow_events(std::uint16_t latest);
  void tell_mode_loss(double now);
  // The autopilot's words of the last few seconds, quoted: ` (it said "...", "...")`, or "".
  [[nodiscard]] std::string its_words(double now) const;
  FlightState derive_flight_state();  // from the telemetry, clearing what it shows is over
  [[nodiscard]] Step mode_step(mavlink::FlightMode mode) const;
  void start_stream(Stream s);

  MavlinkSettings s_;
  FrameSink sink_;
  std::shared_ptr<const Px4Events> events_;
  std::optional<std::uint64_t> takeoff_modes_;   // its take-off modes' bits in its arming checks' events
  std::optional<std::uint16_t> event_sequence_;  // the latest of the autopilot's events heard of
  std::optional<std::uint16_t> first_event_;     // the first said while the layer listened
  std::set<std::uint16_t> heard_events_;
  CommandSender commands_;
  Telemetry telemetry_;
  MavlinkCounters counters_;
  double latest_ = 0.0;       // the latest mission time a frame or an update came at
  double last_frame_ = -1e9;  // the autopilot's latest frame
  double last_heartbeat_sent_ = -1e9;
  double last_update_ = -1e9;
  bool connected_ = false;
  bool link_lost_ = false;
  bool battery_low_told_ = false;
  std::deque<Step> steps_;
  bool step_waiting_ = false;
  std::string last_refusal_;
  FenceUpload fence_upload_;
  std::vector<FencePolygon> fence_;
  FenceState fence_state_ = FenceState::None;
  std::string fence_why_;
  bool take_off_blocked_ = false;  // backend_arm refused this take-off: backend_take_off sends nothing
  // A take-off waiting for the autopilot: since when, since when it looked ready, what it waits for (as
  // logged), and when a refused arming is tried again.
  std::optional<double> takeoff_asked_;
  std::optional<double> ready_since_;
  std::string waiting_for_;
  double retry_at_ = -1e9;
  std::string not_ready_;  // the refusal of a take-off that waited `ready_timeout` in vain
  std::string last_try_;   // what it still waited for when, its wait over, it was asked to arm once
  // That last refusal, held until the autopilot says why: ArduPilot sends its "PreArm: ..." just after
  // the refused command's answer.
  struct HeldRefusal {
    std::string what;
    std::uint64_t texts_before = 0;
    double until = 0.0;
  };
  std::optional<HeldRefusal> held_refusal_;
  void release_refusal(double now);
  // The take-off's altitude (mission frame z) until it is reached.
  std::optional<double> takeoff_altitude_;
  bool takeoff_mode_seen_ = false;  // the autopilot was in its own take-off mode (PX4's AUTO.TAKEOFF)
  bool landing_ = false;
  // What is streamed: a velocity, or a point (which moves to `goal_` at `speed_` for a go-to).
  Stream stream_ = Stream::None;
  double stream_since_ = 0.0;
  double last_setpoint_sent_ = -1e9;
  Vec3 velocity_ = Vec3::Zero();
  double yaw_rate_ = 0.0;
  // The shot's reference with the velocity (flown as position, velocity and acceleration targets), and
  // when it came (the stream fills the gaps with it carried on).
  std::optional<TrajectoryTarget> reference_;
  double reference_at_ = 0.0;
  Vec3 point_ = Vec3::Zero(), goal_ = Vec3::Zero();
  double point_speed_ = 0.0;  // m/s the point runs at towards the goal
  DragCompensation drag_;
  EstimateDisagreement disagreement_;  // of the autopilot's velocity with its position, fed forward
  Vec3 point_acceleration_ = Vec3::Zero();
  double yaw_ = 0.0, speed_ = 0.0;
  // The mode cinefleet put the autopilot in and expects it to stay in (nothing: none asked yet).
  std::optional<mavlink::FlightMode> expected_mode_;
  struct PendingModeLoss {
    std::string what;
    double tell_at = 0.0;
  };
  std::optional<PendingModeLoss> mode_loss_;
  bool mode_requested_ = false;
  bool mode_lost_ = false;
  bool mode_seen_ = false;  // the autopilot has reported the expected mode since it accepted it
  double mode_accepted_at_ = -1e9;
};

}  // namespace cf::ual
