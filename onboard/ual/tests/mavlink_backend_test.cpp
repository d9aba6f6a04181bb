// The MAVLink backend's parts, with numbers worked by hand: commands and their answers, telemetry into
// the mission frame, the gimbal's joints.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cf/common/mavlink/message.hpp"
#include "cf/ual/mavlink/command_sender.hpp"
#include "cf/ual/mavlink/telemetry.hpp"
#include "cf/ual/mavlink_payload.hpp"

namespace cf::ual {
namespace {

namespace mav = cf::mavlink;
using mav::CommandResult;

mav::Frame ack(std::uint16_t command, CommandResult result) {
  auto f = mav::make_frame(
      "COMMAND_ACK",
      {{"command", static_cast<double>(command)}, {"result", static_cast<double>(result)}, {"target_system", 191}});
  return *f;
}

TEST(CommandSender, RetriesWithTheConfirmationCountedUpThenGivesUp) {
  // Arrange: 0.5 s a try, 3 retries.
  std::vector<mav::Frame> sent;
  CommandSender s(CommandSettings{}, [&](const mav::Frame& f) { sent.push_back(f); });
  std::optional<std::optional<CommandResult>> outcome;
  // Act
  s.send(mav::kCmdComponentArmDisarm, {1, 0, 0, 0, 0, 0, 0}, 0.0, [&](auto r) { outcome = r; });
  for (int k = 1; k <= 22; ++k) s.tick(0.1 * k);
  // Assert: tries at 0, 0.5, 1.0, 1.5 (confirmation 0..3), given up 0.5 s after the last, no answer.
  ASSERT_EQ(sent.size(), 4u);
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_EQ(mav::Message(sent[i]).get("confirmation"), static_cast<double>(i));
    EXPECT_EQ(mav::Message(sent[i]).get("command"), 400.0);
    EXPECT_EQ(mav::Message(sent[i]).get("param1"), 1.0);
  }
  ASSERT_TRUE(outcome.has_value());
  EXPECT_FALSE(outcome->has_value());
  EXPECT_EQ(s.timeouts(), 1);
  EXPECT_EQ(s.waiting(), 0u);
}

TEST(CommandSender, InProgressWaitsAndTheSameCommandQueuesBehindTheOneInFlight) {
  // Arrange
  std::vector<mav::Frame> sent;
  CommandSender s(CommandSettings{}, [&](const mav::Frame& f) { sent.push_back(f); });
  std::vector<std::optional<CommandResult>> results;
  s.send(mav::kCmdSetMessageInterval, {33, 20000, 0, 0, 0, 0, 0}, 0.0, [&](auto r) { results.push_back(r); });
  s.send(mav::kCmdSetMessageInterval, {31, 20000, 0, 0, 0, 0, 0}, 0.0, [&](auto r) { results.push_back(r); });
  // Act: the first is in progress at 0.4 s (its timeout starts again), accepted at 0.8 s; the second denied.
  s.on_ack(mav::Message(ack(mav::kCmdSetMessageInterval, CommandResult::InProgress)), 0.4);
  s.tick(0.7);
  const std::size_t sent_before_answer = sent.size();
  s.on_ack(mav::Message(ack(mav::kCmdSetMessageInterval, CommandResult::Accepted)), 0.8);
  s.on_ack(mav::Message(ack(mav::kCmdSetMessageInterval, CommandResult::Denied)), 0.9);
  // Assert: one frame until the first was answered (0.7 s is within its renewed timeout), then the second.
  EXPECT_EQ(sent_before_answer, 1u);
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(mav::Message(sent[1]).get("param1"), 31.0);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0], CommandResult::Accepted);
  EXPECT_EQ(results[1], CommandResult::Denied);
}

TEST(Telemetry, PutsTheAutopilotsPositionInTheMissionFrameAndFindsItsLocalOrigin) {
  // Arrange: mission origin at 37.0 N, -6.0 E, 50 m; a point 1e-4 degrees north (11.09 m at 37 N: the
  // meridian's radius of curvature there is 6,355.5 km, 6,355,500 * 1e-4 * pi / 180 = 11.092 m) and 10 m up.
  Telemetry t;
  t.set_origin({37.0, -6.0, 50.0});
  auto local = mav::make_frame(
      "LOCAL_POSITION_NED",
      {{"time_boot_ms", 1000}, {"x", 1.0}, {"y", 2.0}, {"z", -10.0}, {"vx", 1.0}, {"vy", -0.5}, {"vz", 0.2}});
  auto global = mav::make_frame("GLOBAL_POSITION_INT", {{"time_boot_ms", 1000},
                                                        {"lat", 370001000},
                                                        {"lon", -60000000},
                                                        {"alt", 60000},
                                                        {"vx", 100},
                                                        {"vy", -50},
                                                        {"vz", 20}});
  // Act
  t.on_message(mav::Message(*local), 1.0);
  const bool position = t.on_message(mav::Message(*global), 1.0);
  // Assert
  ASSERT_TRUE(position);
  const Vec3 p = t.state().position;
  EXPECT_NEAR(p.x(), 0.0, 1e-3);
  EXPECT_NEAR(p.y(), 11.092, 0.01);
  EXPECT_NEAR(p.z(), 10.0, 0.01);
  // NED (1, -0.5, 0.2) m/s is ENU (-0.5, 1, -0.2).
  EXPECT_NEAR(t.state().velocity.x(), -0.5, 1e-6);  // LOCAL_POSITION_NED is in floats
  EXPECT_NEAR(t.state().velocity.y(), 1.0, 1e-6);
  EXPECT_NEAR(t.state().velocity.z(), -0.2, 1e-6);
  // Its local origin: the position less the local NED (1, 2, -10), i.e. ENU (2, 1, 10).
  ASSERT_TRUE(t.local_origin());
  EXPECT_NEAR(t.local_origin()->x(), -2.0, 1e-3);
  EXPECT_NEAR(t.local_origin()->y(), 11.092 - 1.0, 0.01);
  EXPECT_NEAR(t.local_origin()->z(), 0.0, 0.01);
  // A mission point 5 m east of the origin, in its local NED: north 0 - 10.092, east 5 + 2, down 0.
  const Vec3 ned = *t.to_local_ned(Vec3(5.0, 0.0, 0.0));
  EXPECT_NEAR(ned.x(), -10.092, 0.01);
  EXPECT_NEAR(ned.y(), 7.0, 1e-3);
  EXPECT_NEAR(ned.z(), 0.0, 0.01);
}

TEST(Telemetry, StampsAPositionWithWhenTheAutopilotTookIt) {
  // Arrange: samples taken at boot times 1.00, 1.02, 1.04 s arrive 30, 40 and 30 ms later, at mission
  // times 10.03, 10.06, 10.07: the least gap, 9.03 s, is the clocks' offset.
  Telemetry t;
  t.set_origin({37.0, -6.0, 50.0});
  auto at = [&](double boot_ms, double now) {
    auto f =
        mav::make_frame("GLOBAL_POSITION_INT", {{"time_boot_ms", boot_ms}, {"lat", 370000000}, {"lon", -60000000}});
    t.on_message(mav::Message(*f), now);
    return t.state().stamp;
  };
  // Act
  const double first = at(1000, 10.03);
  const double second = at(1020, 10.06);
  const double third = at(1040, 10.07);
  const double after_restart = at(500, 12.0);  // its boot clock began again
  // Assert
  EXPECT_NEAR(first, 10.03, 1e-9);
  EXPECT_NEAR(second, 10.05 + 0.0015, 1e-6);  // 1.02 + 9.03, and 5 % of the 30 ms since the last: drift allowed
  EXPECT_NEAR(third, 10.07, 1e-4);            // the 9.03 s gap again
  EXPECT_NEAR(after_restart, 12.0, 1e-9);
}

TEST(Telemetry, FollowsAnAutopilotClockThatRunsSlow) {
  // Arrange: PX4's SIH in lockstep on a loaded machine: its boot clock 1.25 % slow; each sample 30 ms late.
  Telemetry t;
  t.set_origin({37.0, -6.0, 50.0});
  double stamp = 0.0, now = 0.0;
  // Act: 100 s of samples at 50 Hz.
  for (int i = 0; i < 5000; ++i) {
    now = 10.0 + 0.02 * i;
    const double boot = 1.0 + 0.02 * i * 0.9875;
    auto f = mav::make_frame("GLOBAL_POSITION_INT",
                             {{"time_boot_ms", std::floor(boot * 1000.0)}, {"lat", 370000000}, {"lon", -60000000}});
    t.on_message(mav::Message(*f), now + 0.03);
    stamp = t.state().stamp;
  }
  // Assert: the last one stamped when it arrived less the least latency seen (here none: every sample is as
  // late, and a constant latency cannot be told from the clocks' offset), not 1.25 s early as the slow
  // clock would put it; 1 ms for the boot clock's milliseconds.
  EXPECT_NEAR(stamp, now + 0.03, 0.002);
}

TEST(Telemetry, ReadsArmedModeGpsAndBattery) {
  // Arrange
  Telemetry t;
  auto hb = mav::make_frame("HEARTBEAT", {{"autopilot", 12}, {"base_mode", 129}, {"custom_mode", 393216}});
  auto gps = mav::make_frame("GPS_RAW_INT", {{"fix_type", 6}, {"satellites_visible", 17}, {"eph", 80}});
  auto battery = mav::make_frame("BATTERY_STATUS", {{"battery_remaining", 64}});
  // Act
  for (const auto* f : {&*hb, &*gps, &*battery}) t.on_message(mav::Message(*f), 2.0);
  // Assert: armed (128), PX4 OFFBOARD (main mode 6 << 16 = 393216), RTK fixed, 0.8 HDOP, 64 %.
  EXPECT_TRUE(t.status().armed);
  EXPECT_EQ(t.status().autopilot, mav::Autopilot::Px4);
  EXPECT_EQ(mav::flight_mode(mav::Autopilot::Px4, t.status().custom_mode), mav::FlightMode::Offboard);
  EXPECT_EQ(t.state().gps_fix, GpsFix::Rtk);
  EXPECT_EQ(t.state().satellites, 17);
  EXPECT_DOUBLE_EQ(t.state().hdop, 0.8);
  EXPECT_DOUBLE_EQ(t.state().battery, 0.64);
}

TEST(Telemetry, ReadsTheAutopilotsBatteryFailsafeLevelsAsLow) {
  // Arrange: MAV_BATTERY_CHARGE_STATE OK 1, LOW 2, CRITICAL 3, EMERGENCY 4, FAILED 5 (a pack fault, not
  // its charge).
  Telemetry t;
  std::vector<bool> low;
  // Act
  for (int charge : {1, 2, 3, 4, 5, 0}) {
    auto f =
        mav::make_frame("BATTERY_STATUS", {{"battery_remaining", 27}, {"charge_state", static_cast<double>(charge)}});
    t.on_message(mav::Message(*f), 2.0);
    low.push_back(t.state().battery_low);
  }
  // Assert
  EXPECT_EQ(low, (std::vector<bool>{false, true, true, true, false, false}));
  EXPECT_EQ(t.status().battery_charge_state, 0);
}

TEST(Telemetry, KeepsItsLatestWordsButDebugOnesAndWhenTheyCame) {
  // Arrange
  Telemetry t;
  // Act: seven warnings from 1 s on, a notice and a debug message after them.
  for (int i = 1; i <= 7; ++i) t.set_text("warning " + std::to_string(i), mav::kSeverityWarning, i);
  t.set_text("Circle fence breached", mav::kSeverityInfo, 8.0);
  t.set_text("gyro bias", mav::kSeverityDebug, 9.0);
  // Assert: the last six words but the debug one, oldest first, with their times; the debug one is the
  // latest text.
  ASSERT_EQ(t.last_words().size(), 6u);
  EXPECT_EQ(t.last_words().front().text, "warning 3");
  EXPECT_DOUBLE_EQ(t.last_words().front().time, 3.0);
  EXPECT_EQ(t.last_words().back().text, "Circle fence breached");
  EXPECT_EQ(t.last_text(), "gyro bias");
}

TEST(GimbalJoints, AreTheAnglesOfTheCameraFromTheBody) {
  // Arrange: body yawed 90 degrees; the camera panned 30 degrees from it and tilted 20 degrees down.
  const Quat body(Eigen::AngleAxisd(deg2rad(90.0), Vec3::UnitZ()));
  const Quat camera = body * Quat(Eigen::AngleAxisd(deg2rad(30.0), Vec3::UnitZ())) *
                      Quat(Eigen::AngleAxisd(deg2rad(20.0), Vec3::UnitY()));
  // Act
  const Vec3 j = gimbal_joints(body, camera);
  // Assert
  EXPECT_NEAR(rad2deg(j.x()), 0.0, 1e-9);
  EXPECT_NEAR(rad2deg(j.y()), 20.0, 1e-9);
  EXPECT_NEAR(rad2deg(j.z()), 30.0, 1e-9);
}

}  // namespace
}  // namespace cf::ual
