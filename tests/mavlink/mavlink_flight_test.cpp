// The vehicle layer's MAVLink backend flying the simulator's MAVLink autopilot, each end
// through the real codec (encoded, sequenced, parsed), in one process on a stepped clock: take-off,
// velocity setpoints, a go-to and landing for PX4 and ArduPilot, and the faults a real autopilot shows
// (OFFBOARD refused without a stream, arming refused without GPS, the offboard-loss failsafe, the link
// lost, a second system on the link).
#include <gtest/gtest.h>

#include <deque>
#include <memory>

#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/common/mavlink/protocol.hpp"
#include "cf/simulator/mavlink_vehicle_server.hpp"
#include "cf/ual/mavlink_payload.hpp"
#include "cf/ual/mavlink_vehicle.hpp"

namespace cf {
namespace {

namespace mav = cf::mavlink;
using mav::Autopilot;

// One direction of the link: frames encoded with the sender's sequence, bytes parsed at the far end.
struct Wire {
  std::uint8_t sequence = 0;
  std::deque<std::vector<std::uint8_t>> bytes;
  mav::FrameParser parser;
  bool cut = false;  // the radio is out: what is sent is lost
  void put(const mav::Frame& f) {
    mav::Frame out = f;
    out.sequence = sequence++;
    auto b = mav::encode(out);
    ASSERT_TRUE(b) << b.error().message;
    if (!cut) bytes.push_back(*b);
  }
  std::vector<mav::Frame> take() {
    std::vector<mav::Frame> out;
    while (!bytes.empty()) {
      auto got = parser.push(bytes.front());
      out.insert(out.end(), got.begin(), got.end());
      bytes.pop_front();
    }
    return out;
  }
};

class MavlinkFlight : public ::testing::TestWithParam<Autopilot> {
 protected:
  MavlinkFlight() { start(spec()); }
  // The drone, its MAVLink autopilot and the vehicle layer, anew.
  void start(const DroneSpec& d) {
    drone_ = std::make_unique<sim::SimDrone>(d, sim::SimSettings{}, 1);
    server_ = std::make_unique<sim::MavlinkVehicleServer>(*drone_, frame_, server_settings(),
                                                          [this](const mav::Frame& f) { to_ual_.put(f); });
    vehicle_ = std::make_unique<ual::MavlinkVehicle>(ual::VehicleSettings{}, vehicle_settings_,
                                                     [this](const mav::Frame& f) { to_sim_.put(f); });
    vehicle_->set_origin(frame_.origin());
    payload_ =
        std::make_unique<ual::MavlinkPayload>(ual::PayloadSettings{}, [this](const mav::Frame& f) { to_sim_.put(f); });
  }
  static DroneSpec spec() {
    DroneSpec d;
    d.id = "d1";
    d.home = Vec3(12.0, -4.0, 3.0);  // not the mission origin (3 m up a slope); its local origin is here
    return d;
  }
  [[nodiscard]] sim::MavlinkServerSettings server_settings() const {
    sim::MavlinkServerSettings s;
    s.dialect = GetParam();
    s.reject_fence = reject_fence_;
    s.booted_before = booted_before_;
    s.system_id = system_id_;
    s.camera = camera_;
    return s;
  }
  // Steps the world `seconds`: physics at 100 Hz, the autopilot's telemetry at 50, the vehicle layer's
  // stream at 30 and its watchdogs at 20; `each` runs before every step (the shot executor's part).
  void fly(double seconds, const std::function<void()>& each = {}) {
    const int steps = static_cast<int>(std::round(seconds / 0.01));
    for (int k = 0; k < steps; ++k) {
      ++tick_;
      now_ = tick_ * 0.01;
      if (each) each();
      drone_->step(now_, 0.01);
      if (tick_ % 2 == 0) server_->update(now_);
      for (const auto& f : to_sim_.take()) server_->on_frame(f, now_);
      for (const auto& f : to_ual_.take()) {
        if (const auto st = vehicle_->on_frame(f, now_)) last_state_ = *st;
        // As the component does: the payload speaks to the autopilot the vehicle layer found.
        if (vehicle_->autopilot_system()) payload_->set_autopilot(*vehicle_->autopilot_system(), vehicle_->autopilot());
        if (const auto g = payload_->on_frame(f, vehicle_->telemetry().state().attitude, now_)) last_gimbal_ = *g;
      }
      if (tick_ % 3 == 0) {
        vehicle_->update(now_);
        payload_->tick(now_);
      }
      if (tick_ % 5 == 0) vehicle_->tick(now_);
    }
  }
  bool fly_until(double timeout, const std::function<bool()>& done, const std::function<void()>& each = {}) {
    for (double t = 0; t < timeout; t += 0.1) {
      fly(0.1, each);
      if (done()) return true;
    }
    return false;
  }
  void take_off_to(double altitude) {
    ASSERT_TRUE(fly_until(3.0, [&] { return vehicle_->has_state(); })) << "no state from the autopilot";
    ASSERT_TRUE(vehicle_->take_off(altitude, now_));
    ASSERT_TRUE(fly_until(15.0, [&] { return vehicle_->flight_state() == FlightState::FlyingAuto; }))
        << "still " << to_string(vehicle_->flight_state()) << "; " << vehicle_->last_refusal();
  }
  std::function<void()> velocity(const Vec3& v) {
    return [this, v] { (void)vehicle_->set_velocity(v, 0.0, now_, AvoidanceRole::Shooting); };
  }

  LocalFrame frame_{GeoPoint{37.41, -6.0, 30.0}};
  Wire to_sim_, to_ual_;
  std::unique_ptr<sim::SimDrone> drone_;
  std::unique_ptr<sim::MavlinkVehicleServer> server_;
  std::unique_ptr<ual::MavlinkVehicle> vehicle_;
  std::unique_ptr<ual::MavlinkPayload> payload_;
  VehicleState last_state_;
  std::optional<ual::GimbalReading> last_gimbal_;
  int tick_ = 0;
  bool reject_fence_ = false;
  double booted_before_ = 60.0;  // the autopilot's GPS fix and EKF start-up behind it
  std::uint8_t system_id_ = 1;
  bool camera_ = true;
  ual::MavlinkSettings vehicle_settings_;
  double now_ = 0.0;
};

TEST_P(MavlinkFlight, TakesOffFliesVelocityAndAGoToAndLands) {
  // Arrange
  take_off_to(6.0);
  const Vec3 climbed = drone_->model.position();
  // Act: 3 s east at 2 m/s, then a go-to 10 m north at 3 m/s, then land.
  fly(3.0, velocity(Vec3(2.0, 0.0, 0.0)));
  const Vec3 after_velocity = drone_->model.position();
  const Vec3 speed = drone_->model.velocity();
  const Vec3 goal = after_velocity + Vec3(0.0, 10.0, 0.0);
  ASSERT_TRUE(vehicle_->go_to(goal, 0.0, 3.0, now_));
  fly(7.0);
  const Vec3 after_go_to = drone_->model.position();
  ASSERT_TRUE(vehicle_->land(now_));
  const bool landed = fly_until(20.0, [&] { return vehicle_->flight_state() == FlightState::LandedDisarmed; });
  // Assert
  EXPECT_NEAR(climbed.z(), 3.0 + 6.0, 0.35);
  EXPECT_NEAR(climbed.x(), 12.0, 0.2);  // straight up from home
  EXPECT_NEAR(speed.x(), 2.0, 0.1);
  EXPECT_NEAR(speed.y(), 0.0, 0.1);
  EXPECT_GT(after_velocity.x() - climbed.x(), 4.5);
  EXPECT_EQ(server_->mode(),
            vehicle_->flight_state() == FlightState::LandedDisarmed ? mav::FlightMode::Land : server_->mode());
  EXPECT_LT((after_go_to - goal).norm(), 0.5) << after_go_to.transpose() << " vs " << goal.transpose();
  EXPECT_TRUE(landed) << to_string(vehicle_->flight_state());
  EXPECT_LT(drone_->model.position().z(), 3.05);
  // What the layer reported is the autopilot's position in the mission frame (GPS noise 2 cm).
  EXPECT_LT((last_state_.position - drone_->model.position()).norm(), 0.15);
  EXPECT_EQ(vehicle_->counters().refusals, 0u) << vehicle_->last_refusal();
  EXPECT_EQ(to_ual_.parser.counters().bad_crc + to_sim_.parser.counters().bad_crc, 0u);
}

TEST_P(MavlinkFlight, ATakeOffWaitsForAGpsFixAndIsRefusedWithWhyOnceItsWaitIsOver) {
  // Arrange: the GPS lost from t=0.5 s on; the layer waits 3 s for the autopilot to be ready.
  vehicle_settings_.ready_timeout = 3.0;
  DroneSpec d = spec();
  d.faults.push_back({SimFault::Kind::GpsLoss, 0.5, 0.0, 1000.0});
  start(d);
  ASSERT_TRUE(fly_until(3.0, [&] { return vehicle_->has_state(); }));
  fly(0.5);
  (void)vehicle_->take_notices();
  // Act
  ASSERT_TRUE(vehicle_->take_off(5.0, now_));
  fly(2.0);
  const auto waiting = vehicle_->take_notices();
  fly(3.0);  // the wait's 3 s, the refusal, and up to 1 s for the autopilot to say why
  const auto after = vehicle_->take_notices();
  // Assert: no arming tried and nothing refused while it waits; then the refusal says what it waited for.
  EXPECT_TRUE(waiting.empty());
  EXPECT_EQ(vehicle_->flight_state(), FlightState::LandedDisarmed);
  EXPECT_FALSE(drone_->autopilot.armed());
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].kind, ual::VehicleNotice::Kind::Refusal);
  EXPECT_NE(after[0].message.find("not ready to arm after 3 s: no 3-D GPS fix"), std::string::npos) << after[0].message;
  EXPECT_NE(after[0].message.find("asked to arm all the same, it refused ARM: MAV_RESULT_DENIED (2)"),
            std::string::npos)
      << after[0].message;
  EXPECT_NE(after[0].message.find("GPS"), std::string::npos) << after[0].message;
}

TEST_P(MavlinkFlight, ATakeOffOrderedBeforeTheAutopilotsEkfHasAPositionWaitsAndFlies) {
  // Arrange: the autopilot switched on with the mission (ArduPilot's EKF takes 40 s, PX4's 2 s).
  booted_before_ = 0.0;
  start(spec());
  ASSERT_TRUE(fly_until(3.0, [&] { return vehicle_->has_state(); }));
  // Act
  ASSERT_TRUE(vehicle_->take_off(5.0, now_));
  const double asked = now_;
  const bool flying = fly_until(60.0, [&] { return vehicle_->flight_state() == FlightState::FlyingAuto; });
  // Assert: armed once its EKF had a position, not refused before.
  ASSERT_TRUE(flying) << vehicle_->last_refusal();
  EXPECT_EQ(vehicle_->counters().refusals, 0u) << vehicle_->last_refusal();
  const double position_at = GetParam() == Autopilot::ArduPilot ? 40.0 : 2.0;
  EXPECT_GT(now_, position_at);
  EXPECT_LT(asked, position_at);
}

TEST_P(MavlinkFlight, TheAutopilotIsFoundFromItsHeartbeat) {
  // Arrange: an autopilot of system 3 (PX4's SITL instance 2), the layer told no id.
  system_id_ = 3;
  start(spec());
  // Act
  take_off_to(5.0);
  fly(2.0, velocity(Vec3(1.0, 0.0, 0.0)));
  // Assert
  EXPECT_EQ(vehicle_->autopilot_system(), std::optional<std::uint8_t>(3));
  EXPECT_NEAR(drone_->model.velocity().x(), 1.0, 0.1);
  EXPECT_EQ(vehicle_->counters().from_others, 0u);
}

TEST_P(MavlinkFlight, TheLinkLostIsAnEmergencyAndItsReturnIsSeen) {
  // Arrange
  take_off_to(5.0);
  // Act: 2 s without anything from the autopilot.
  to_ual_.cut = true;
  double emergency_after = -1.0;
  const double cut_at = now_;
  fly_until(2.0, [&] {
    if (emergency_after < 0 && vehicle_->flight_state() == FlightState::Emergency) emergency_after = now_ - cut_at;
    return false;
  });
  to_ual_.cut = false;
  const bool back = fly_until(2.0, [&] { return vehicle_->flight_state() == FlightState::FlyingAuto; });
  // Assert: noticed within the layer's state timeout and its link timeout (1 s each).
  EXPECT_GT(emergency_after, 0.9);
  EXPECT_LT(emergency_after, 1.2);
  EXPECT_TRUE(back);
  EXPECT_GT(to_ual_.parser.counters().lost, 50u);  // the frames the cut lost, from the sequence numbers
}

TEST_P(MavlinkFlight, ArmingRefusedByThePreArmChecksIsNoticedWithTheAutopilotsWords) {
  // Arrange: its pre-arm checks fail for the first 100 s (an injected fault). PX4 says nothing of them
  // before it is asked to arm; ArduPilot reports them failing (SYS_STATUS) and says why every 30 s.
  vehicle_settings_.ready_timeout = 2.0;
  vehicle_settings_.arming_grace = 0.0;
  DroneSpec d = spec();
  d.faults.push_back({SimFault::Kind::ArmingRefused, 0.0, 0.0, 100.0});
  start(d);
  ASSERT_TRUE(fly_until(3.0, [&] { return vehicle_->has_state(); }));
  (void)vehicle_->take_notices();
  // Act
  ASSERT_TRUE(vehicle_->take_off(5.0, now_));
  fly(4.0);  // the wait's 2 s, the refusal, and up to 1 s for the autopilot to say why
  // Assert: still landed, and the layer tells the drone why in the autopilot's words (the shot executor's
  // take-off gets it): PX4's refusal of the arming, or ArduPilot's checks that never passed and its
  // refusal when asked all the same.
  EXPECT_EQ(vehicle_->flight_state(), FlightState::LandedDisarmed);
  EXPECT_FALSE(drone_->autopilot.armed());
  const auto notices = vehicle_->take_notices();
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0].kind, ual::VehicleNotice::Kind::Refusal);
  const char* why = GetParam() == Autopilot::Px4 ? "ARM: MAV_RESULT_DENIED (2)" : "its pre-arm checks do not pass";
  EXPECT_NE(notices[0].message.find(why), std::string::npos) << notices[0].message;
  const char* words = GetParam() == Autopilot::Px4 ? "Preflight Fail" : "PreArm: 3D Accel calibration needed";
  EXPECT_NE(notices[0].message.find(words), std::string::npos) << notices[0].message;
}

TEST_P(MavlinkFlight, ACameraThatNeverAnswersIsAProblemTheCameraStateSays) {
  // Arrange: no camera on the link (PX4 SITL has none).
  camera_ = false;
  start(spec());
  take_off_to(5.0);
  std::vector<ual::CameraReading> changes;
  payload_->on_camera_change([&](const ual::CameraReading& c) { changes.push_back(c); });
  // Act
  payload_->command_camera({true, 2.0, true}, now_);
  fly(3.0);
  // Assert: not recording, and said why (after the command's four tries).
  ASSERT_FALSE(changes.empty());
  EXPECT_FALSE(changes.back().recording);
  EXPECT_EQ(changes.back().problem,
            "not recorded: the camera refused to start recording (VIDEO_START_CAPTURE: no answer)");
}

TEST_P(MavlinkFlight, AnInjectedLinkCutPassesNothingEitherWay) {
  // Arrange: the link between the companion and the autopilot cut for the first 2 s.
  DroneSpec d = spec();
  d.faults.push_back({SimFault::Kind::AutopilotLinkLoss, 0.0, 0.0, 2.0});
  start(d);
  // Act
  fly(1.9);
  const bool state_during = vehicle_->has_state();
  const bool back = fly_until(1.0, [&] { return vehicle_->has_state(); });
  // Assert: nothing came during the cut (the layer's heartbeats and interval requests did not reach it
  // either), then the telemetry.
  EXPECT_FALSE(state_during);
  EXPECT_TRUE(back);
  EXPECT_GE(now_, 2.0);
  EXPECT_GT(server_->cut(), 1u);
}

TEST_P(MavlinkFlight, AfterALinkLossTheAutopilotsFailsafeIsSeenAndTheLayerMayFlyAgain) {
  // Arrange: flying 2 m/s east on setpoints (PX4 in OFFBOARD, ArduPilot in GUIDED).
  take_off_to(5.0);
  fly(2.0, velocity(Vec3(2.0, 0.0, 0.0)));
  (void)vehicle_->take_notices();
  // Act: the link cut both ways for 2 s (the shot executor's setpoints go on: the layer refuses them).
  to_ual_.cut = to_sim_.cut = true;
  fly(2.0, velocity(Vec3(2.0, 0.0, 0.0)));
  const auto during = vehicle_->take_notices();
  const auto mode_at_the_end_of_the_cut = server_->mode();
  const Vec3 speed_at_the_end_of_the_cut = drone_->model.velocity();
  to_ual_.cut = to_sim_.cut = false;
  const bool back = fly_until(2.0, [&] { return vehicle_->flight_state() == FlightState::FlyingAuto; });
  const auto after = vehicle_->take_notices();
  fly(1.5, velocity(Vec3(0.0, 1.0, 0.0)));
  // Assert: lost (emergency) with the reason; PX4's offboard-loss failsafe held it (COM_OF_LOSS_T 1 s),
  // ArduPilot flies on until its guided timeout (3 s); back, the layer says what the autopilot is in,
  // does not take its failsafe for a pilot's switch, and flies a new setpoint (PX4 put in OFFBOARD again).
  ASSERT_EQ(during.size(), 1u);
  EXPECT_EQ(during[0].kind, ual::VehicleNotice::Kind::AutopilotLost);
  EXPECT_NE(during[0].message.find(" for 1.0 s"), std::string::npos) << during[0].message;  // state or link
  if (GetParam() == Autopilot::Px4) {
    EXPECT_EQ(mode_at_the_end_of_the_cut, mav::FlightMode::Hold);
    EXPECT_LT(speed_at_the_end_of_the_cut.norm(), 0.8);  // braking from 2 m/s since t = 1 s
  } else {
    EXPECT_EQ(mode_at_the_end_of_the_cut, mav::FlightMode::Offboard);  // GUIDED
    EXPECT_NEAR(speed_at_the_end_of_the_cut.x(), 2.0, 0.2);
  }
  EXPECT_TRUE(back);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0].kind, ual::VehicleNotice::Kind::AutopilotBack);
  const char* mode = GetParam() == Autopilot::Px4 ? "AUTO.LOITER" : "GUIDED";
  EXPECT_NE(after[0].message.find(mode), std::string::npos) << after[0].message;
  EXPECT_EQ(vehicle_->counters().mode_losses, 0u);
  EXPECT_EQ(server_->mode(), mav::FlightMode::Offboard);
  EXPECT_NEAR(drone_->model.velocity().y(), 1.0, 0.2);
  EXPECT_NEAR(drone_->model.velocity().x(), 0.0, 0.2);
}

TEST_P(MavlinkFlight, TheAutopilotsBatteryFailsafeIsToldOnceWithTheChargeAndInTheState) {
  // Arrange: flying; its pack drops to 40 % at t = 6 s, then to 12 % at t = 9 s (the autopilot's failsafe
  // calls 15 % low).
  DroneSpec d = spec();
  d.faults.push_back({SimFault::Kind::BatteryDrop, 6.0, 0.40, 0.0});
  d.faults.push_back({SimFault::Kind::BatteryDrop, 9.0, 0.12, 0.0});
  start(d);
  take_off_to(5.0);
  (void)vehicle_->take_notices();
  // Act
  fly(6.0 - now_ + 1.5);
  const auto at_40 = vehicle_->take_notices();
  const bool low_at_40 = last_state_.battery_low;
  fly(9.0 - now_ + 1.5);
  const auto at_12 = vehicle_->take_notices();
  fly(2.0);
  const auto later = vehicle_->take_notices();
  // Assert: nothing at 40 %; at 12 % one notice with the charge, the state says low from then on.
  EXPECT_TRUE(at_40.empty());
  EXPECT_FALSE(low_at_40);
  ASSERT_EQ(at_12.size(), 1u);
  EXPECT_EQ(at_12[0].kind, ual::VehicleNotice::Kind::BatteryLow);
  EXPECT_EQ(at_12[0].message, "the autopilot's battery failsafe: low with 12 % left");
  EXPECT_TRUE(last_state_.battery_low);
  EXPECT_TRUE(later.empty());
}

TEST_P(MavlinkFlight, FramesOfASecondSystemAreIgnoredAndCounted) {
  // Arrange
  take_off_to(5.0);
  fly(1.0, velocity(Vec3(1.0, 0.0, 0.0)));
  // Act: another autopilot (system 2) on the same link says it is disarmed in another mode.
  auto hb = mav::make_frame("HEARTBEAT", {{"type", 2}, {"autopilot", 12}, {"custom_mode", 0}, {"base_mode", 1}});
  ASSERT_TRUE(hb);
  hb->system_id = 2;
  hb->component_id = 1;
  for (int i = 0; i < 5; ++i) to_ual_.put(*hb);
  fly(1.0, velocity(Vec3(1.0, 0.0, 0.0)));
  // Assert
  EXPECT_EQ(vehicle_->counters().from_others, 5u);
  EXPECT_EQ(vehicle_->flight_state(), FlightState::FlyingAuto);
  EXPECT_NEAR(drone_->model.velocity().x(), 1.0, 0.1);
}

TEST_P(MavlinkFlight, TheGimbalPointsWhereAskedAtEveryHeadingAndTheCameraRecordsAndZooms) {
  // Arrange: hovering, the drone turned to face south-west (its heading is not the camera's).
  take_off_to(5.0);
  fly(3.0, [&] { (void)vehicle_->set_velocity(Vec3::Zero(), 0.8, now_, AvoidanceRole::Shooting); });
  const double heading = drone_->model.yaw();
  // Act: the camera to look north-east, 20 degrees down; recording at zoom 4.5.
  std::vector<ual::CameraReading> camera_changes;
  payload_->on_camera_change([&](const ual::CameraReading& c) { camera_changes.push_back(c); });
  payload_->command_camera({true, 4.5, false}, now_);
  const Vec3 look = Vec3(std::cos(deg2rad(45.0)), std::sin(deg2rad(45.0)), -std::tan(deg2rad(20.0))).normalized();
  const Quat wanted(level_look_rotation(look, 0.0));
  fly(2.0, [&] {
    (void)vehicle_->set_velocity(Vec3::Zero(), 0.0, now_, AvoidanceRole::Shooting);
    if (tick_ % 2 == 0) payload_->command_gimbal(wanted, drone_->model.attitude(), now_);
  });
  // Assert: the camera (the simulator's truth) and its reported state both look where asked.
  EXPECT_GT(std::abs(wrap_angle(heading - deg2rad(45.0))), deg2rad(60.0));
  const Quat camera(drone_->gimbal.camera());
  EXPECT_LT(rad2deg(angle_between(Vec3(camera * Vec3::UnitX()), look)), 0.5);
  EXPECT_TRUE(payload_->gimbal_controlled());
  ASSERT_TRUE(last_gimbal_);
  EXPECT_LT(rad2deg(Eigen::AngleAxisd(last_gimbal_->camera.conjugate() * camera).angle()), 0.5);
  EXPECT_TRUE(drone_->camera.recording);
  EXPECT_NEAR(drone_->camera.zoom, 4.5, 1e-4);  // 50 % of a 1-8 range
  EXPECT_FALSE(drone_->camera.autofocus);
  ASSERT_EQ(camera_changes.size(), 3u);  // video, zoom, focus: each accepted by the camera
  EXPECT_TRUE(payload_->camera().recording);
  EXPECT_NEAR(payload_->camera().zoom, 4.5, 1e-9);
}

TEST_P(MavlinkFlight, TheGimbalPointsWhereAskedWhileTheDroneLeansIntoATurn) {
  // Arrange: circling at 5 m/s, 0.5 rad/s (2.5 m/s2 towards the centre: a lean of 14 degrees); the camera
  // to look 40 degrees down to the east, across the lean (where ArduPilot's servo mount, asked for the
  // angles themselves, is degrees off).
  take_off_to(8.0);
  const Vec3 look = Vec3(1.0, 0.0, -std::tan(deg2rad(40.0))).normalized();
  const Quat wanted(level_look_rotation(look, 0.0));
  const double start = now_;
  const auto circle = [&] {
    const double a = 0.5 * (now_ - start);
    (void)vehicle_->set_velocity(Vec3(-5.0 * std::sin(a), 5.0 * std::cos(a), 0.0), 0.0, now_, AvoidanceRole::Shooting);
    if (tick_ % 2 == 0) payload_->command_gimbal(wanted, drone_->model.attitude(), now_);
  };
  fly(4.0, circle);
  // Act: a second more of the turn, the camera measured all through it.
  double worst = 0.0;
  fly(1.0, [&] {
    circle();
    const Quat camera(drone_->gimbal.camera());
    worst = std::max(worst, rad2deg(angle_between(Vec3(camera * Vec3::UnitX()), look)));
  });
  // Assert: the body leans, and the camera (the simulator's truth) and its reported state look where asked.
  const Vec3 up = drone_->model.attitude() * Vec3::UnitZ();
  EXPECT_GT(rad2deg(std::acos(up.z())), 10.0);
  EXPECT_LT(worst, 0.3);
  ASSERT_TRUE(last_gimbal_);
  const Quat camera(drone_->gimbal.camera());
  EXPECT_LT(rad2deg(Eigen::AngleAxisd(last_gimbal_->camera.conjugate() * camera).angle()), 0.3);
}

// A geofence square round the mission origin and a no-fly triangle in it, as WGS-84 polygons.
std::vector<ual::FencePolygon> a_fence(const LocalFrame& frame) {
  const auto at = [&](double x, double y) { return frame.to_geo(Vec3(x, y, 0.0)); };
  return {{true, {at(-100, -100), at(100, -100), at(100, 100), at(-100, 100)}},
          {false, {at(40, 40), at(60, 40), at(50, 60)}}};
}

TEST_P(MavlinkFlight, TheFenceIsUploadedBeforeTheTakeOff) {
  // Arrange
  ASSERT_TRUE(fly_until(3.0, [&] { return vehicle_->has_state(); }));
  const auto fence = a_fence(frame_);
  // Act: the fence and the take-off together (the plan and the first action come within a tick).
  vehicle_->set_fence(fence);
  ASSERT_TRUE(vehicle_->take_off(5.0, now_));
  const bool flying = fly_until(15.0, [&] { return vehicle_->flight_state() == FlightState::FlyingAuto; });
  // Assert: the autopilot holds the two polygons, vertex for vertex (1e-7 degree steps: 1 cm).
  EXPECT_TRUE(flying) << vehicle_->last_refusal();
  EXPECT_EQ(vehicle_->fence_state(), ual::MavlinkVehicle::FenceState::Accepted);
  const auto& held = server_->fence();
  ASSERT_EQ(held.size(), 2u);
  for (std::size_t p = 0; p < 2; ++p) {
    EXPECT_EQ(held[p].inclusion, fence[p].inclusion);
    ASSERT_EQ(held[p].vertices.size(), fence[p].vertices.size());
    for (std::size_t k = 0; k < fence[p].vertices.size(); ++k) {
      EXPECT_NEAR(held[p].vertices[k].lat, fence[p].vertices[k].lat, 1e-7);
      EXPECT_NEAR(held[p].vertices[k].lon, fence[p].vertices[k].lon, 1e-7);
    }
  }
}

TEST_P(MavlinkFlight, TheAutopilotHoldsADroneSentOutOfItsFenceAndTheLayerSeesItTakeOver) {
  // Arrange: up inside the fence (its east side at x = 100 m), the drone at x = 12.
  ASSERT_TRUE(fly_until(3.0, [&] { return vehicle_->has_state(); }));
  vehicle_->set_fence(a_fence(frame_));
  take_off_to(5.0);
  // Act: a companion gone wrong sends it east at 8 m/s for 20 s.
  double breached_at = -1.0;
  fly_until(
      20.0,
      [&] {
        if (breached_at < 0 && drone_->model.position().x() > 100.0) breached_at = now_;
        return false;
      },
      velocity(Vec3(8.0, 0.0, 0.0)));
  // Assert: stopped a few metres past the line (its braking from 8 m/s), held there; the layer in
  // emergency (the autopilot left OFFBOARD on its own).
  ASSERT_GT(breached_at, 0.0);
  EXPECT_LT(drone_->model.position().x(), 115.0);
  EXPECT_LT(drone_->model.velocity().norm(), 0.3);
  EXPECT_EQ(server_->mode(), mav::FlightMode::Hold);
  EXPECT_EQ(vehicle_->flight_state(), FlightState::Emergency);
}

TEST_P(MavlinkFlight, AFenceTheAutopilotRefusesKeepsTheDroneOnTheGroundAndSaysWhy) {
  // Arrange: an autopilot that refuses any fence.
  reject_fence_ = true;
  start(spec());
  ASSERT_TRUE(fly_until(3.0, [&] { return vehicle_->has_state(); }));
  vehicle_->set_fence(a_fence(frame_));
  // Act
  ASSERT_TRUE(vehicle_->take_off(5.0, now_));
  fly(3.0);
  // Assert
  EXPECT_EQ(vehicle_->fence_state(), ual::MavlinkVehicle::FenceState::Rejected);
  EXPECT_FALSE(drone_->autopilot.armed());
  EXPECT_EQ(vehicle_->flight_state(), FlightState::LandedDisarmed);
  EXPECT_NE(vehicle_->last_refusal().find("fence: MAV_MISSION_DENIED (14)"), std::string::npos)
      << vehicle_->last_refusal();
}

INSTANTIATE_TEST_SUITE_P(Dialects, MavlinkFlight, ::testing::Values(Autopilot::Px4, Autopilot::ArduPilot),
                         [](const auto& p) { return std::string(mav::to_string(p.param)); });

// PX4 only: what its OFFBOARD mode asks of a companion computer.
using Px4Flight = MavlinkFlight;

TEST_P(Px4Flight, OffboardIsRefusedWithoutASetpointStream) {
  // Arrange
  take_off_to(5.0);
  std::vector<mav::Frame> acks;
  // Act: a companion that asks for OFFBOARD before streaming anything.
  auto ask = mav::make_frame(
      "COMMAND_LONG",
      {{"target_system", 1}, {"target_component", 1}, {"command", mav::kCmdDoSetMode}, {"param1", 1}, {"param2", 6}});
  ASSERT_TRUE(ask);
  ask->system_id = 191;
  ask->component_id = 191;
  server_->on_frame(*ask, now_);
  for (const auto& f : to_ual_.take()) {
    if (f.message_id == 77) acks.push_back(f);
  }
  // The layer itself streams first and switches after 0.3 s of setpoints.
  fly(1.0, velocity(Vec3(1.0, 0.0, 0.0)));
  // Assert
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(mav::Message(acks[0]).get("result"), static_cast<double>(mav::CommandResult::TemporarilyRejected));
  EXPECT_EQ(server_->mode(), mav::FlightMode::Offboard);
  EXPECT_EQ(vehicle_->counters().refusals, 0u) << vehicle_->last_refusal();
}

TEST_P(Px4Flight, TheOffboardLossFailsafeIsNoticedWithinHalfASecond) {
  // Arrange: flying offboard.
  take_off_to(5.0);
  fly(1.0, velocity(Vec3(1.0, 0.0, 0.0)));
  ASSERT_EQ(server_->mode(), mav::FlightMode::Offboard);
  // Act: the setpoints stop reaching the autopilot (its COM_OF_LOSS_T is 1 s).
  to_sim_.cut = true;
  double failsafe_at = -1.0, noticed_at = -1.0;
  fly_until(3.0, [&] {
    if (failsafe_at < 0 && server_->mode() == mav::FlightMode::Hold) failsafe_at = now_;
    if (noticed_at < 0 && vehicle_->flight_state() == FlightState::Emergency) noticed_at = now_;
    return noticed_at > 0;
  });
  // Assert
  ASSERT_GT(failsafe_at, 0.0);
  ASSERT_GT(noticed_at, 0.0);
  EXPECT_LT(noticed_at - failsafe_at, 0.5);
  EXPECT_EQ(vehicle_->counters().mode_losses, 1u);
}

INSTANTIATE_TEST_SUITE_P(Px4, Px4Flight, ::testing::Values(Autopilot::Px4),
                         [](const auto& p) { return std::string(mav::to_string(p.param)); });

}  // namespace
}  // namespace cf
