// What the MAVLink backend learns from the autopilot's stream, with numbers worked by hand: whether it is
// ready to arm, and the drag its velocity loop leaves out.
#include <gtest/gtest.h>

#include "cf/common/mavlink/message.hpp"
#include "cf/ual/mavlink/arming_readiness.hpp"
#include "cf/ual/mavlink/drag_compensation.hpp"

namespace cf::ual {
namespace {

namespace mav = cf::mavlink;

mav::Message message(const mav::Frame& f) {
  return mav::Message(f);
}

// Feeds one message built from fields into the telemetry.
void feed(Telemetry& t, std::string_view name, std::initializer_list<mav::FieldValue> fields, double now) {
  const auto f = mav::make_frame(name, fields);
  ASSERT_TRUE(f) << f.error().message;
  t.on_message(message(*f), now);
}

// An ArduPilot-like autopilot at the mission origin: heartbeat, a fix of `fix_type`, its EKF flags, and its
// pre-arm checks as SYS_STATUS says them.
Telemetry autopilot(int fix_type, std::uint16_t ekf_flags, bool prearm_ok, bool local_position) {
  Telemetry t;
  t.set_origin({37.41, -6.0, 30.0});
  feed(t, "HEARTBEAT", {{"autopilot", mav::kAutopilotArdupilotmega}, {"type", 2}}, 0.0);
  feed(t, "GPS_RAW_INT", {{"fix_type", static_cast<double>(fix_type)}, {"satellites_visible", 9}}, 0.0);
  feed(t, "EKF_STATUS_REPORT", {{"flags", static_cast<double>(ekf_flags)}}, 0.0);
  feed(t, "SYS_STATUS",
       {{"onboard_control_sensors_present", 0x10000000},
        {"onboard_control_sensors_health", prearm_ok ? 268435456.0 : 0.0}},
       0.0);
  if (local_position) feed(t, "LOCAL_POSITION_NED", {{"time_boot_ms", 1000}}, 0.0);
  feed(t, "GLOBAL_POSITION_INT", {{"time_boot_ms", 1000}, {"lat", 374100000}, {"lon", -60000000}, {"alt", 30000}}, 0.0);
  return t;
}

TEST(ArmingReadiness, SaysWhatTheAutopilotStillLacks) {
  // 0x33F: attitude, velocities and positions, relative and absolute; 0x0A7 lacks the absolute horizontal.
  EXPECT_EQ(arming_blocker(autopilot(3, 0x33F, true, true)), std::nullopt);
  EXPECT_EQ(arming_blocker(autopilot(1, 0x33F, true, true)), "no 3-D GPS fix (9 satellites)");
  EXPECT_EQ(arming_blocker(autopilot(3, 0x33F, true, false)), "no position estimate yet");
  EXPECT_EQ(arming_blocker(autopilot(3, 0x0A7, true, true)),
            "its EKF has no horizontal position from the GPS yet (EKF_STATUS_REPORT flags 0x00a7)");
  EXPECT_EQ(arming_blocker(autopilot(3, 0x33F, false, true)), "its pre-arm checks do not pass");
  EXPECT_EQ(arming_blocker(Telemetry{}), "no heartbeat yet");
}

TEST(DragCompensation, LearnsTheGainThatKeepsTheVehicleOnItsTarget) {
  // Arrange: a vehicle whose speed falls short by its drag: it flies v_ref - (d - k) v_ref / c, with the
  // autopilot's own correction c = 2 /s and a drag d = 1 /s; its trail at steady speed is the shortfall's
  // integral, which the learning drives to zero (k -> d).
  DragCompensation comp(DragCompensationSettings{});
  const Vec3 v_ref(3.0, 0.0, 0.0);
  double target = 0.0, position = 0.0;
  // Act: 60 s at 50 Hz.
  for (int i = 0; i < 3000; ++i) {
    constexpr double dt = 0.02;
    const double speed = 3.0 + 2.0 * (target - position) - (1.0 - comp.gain()) * 3.0 / 2.0;
    target += 3.0 * dt;
    position += speed * dt;
    comp.learn(Vec3(target, 0, 0), v_ref, Vec3::Zero(), Vec3(position, 0, 0), dt);
  }
  // Assert
  EXPECT_NEAR(comp.gain(), 1.0, 0.02);
  EXPECT_NEAR(target - position, 0.0, 0.02);
  EXPECT_NEAR(comp.feed_forward(v_ref).x(), 3.0 * comp.gain(), 1e-12);
  EXPECT_EQ(comp.feed_forward(Vec3(0, 0, 2.0)), Vec3::Zero());  // horizontal only
}

TEST(DragCompensation, LearnsNothingFromAHoverASpeedChangeOrWhenOff) {
  DragCompensation hover(DragCompensationSettings{});
  hover.learn(Vec3(1.0, 0, 0), Vec3(0.5, 0, 0), Vec3::Zero(), Vec3::Zero(), 1.0);  // 0.5 m/s: below min_speed
  EXPECT_EQ(hover.gain(), 0.0);
  DragCompensation speeding_up(DragCompensationSettings{});
  speeding_up.learn(Vec3(1.0, 0, 0), Vec3(3.0, 0, 0), Vec3(1.0, 0, 0), Vec3::Zero(), 1.0);  // 1 m/s^2
  EXPECT_EQ(speeding_up.gain(), 0.0);
  speeding_up.learn(Vec3(1.0, 0, 0), Vec3(3.0, 0, 0), Vec3(0.1, 0, 0), Vec3::Zero(), 1.0);  // steady enough
  EXPECT_NEAR(speeding_up.gain(), DragCompensationSettings{}.learning_rate * 1.0, 1e-12);
  DragCompensationSettings off;
  off.enabled = false;
  DragCompensation none(off);
  none.learn(Vec3(1.0, 0, 0), Vec3(3.0, 0, 0), Vec3::Zero(), Vec3::Zero(), 1.0);
  EXPECT_EQ(none.gain(), 0.0);
  EXPECT_EQ(none.feed_forward(Vec3(3.0, 0, 0)), Vec3::Zero());
}

}  // namespace
}  // namespace cf::ual
