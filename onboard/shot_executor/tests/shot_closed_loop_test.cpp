#include <gtest/gtest.h>

#include <functional>
#include <optional>

#include "cf/common/shots/camera_model.hpp"
#include "cf/shot_executor/shot_executor.hpp"
#include "closed_loop.hpp"

namespace cf::executor {
namespace {

using test::fly;
using test::LoopVehicle;
using test::ShotRun;

// A lateral 15 m to the right and 4 m up of a rail east along y = 0 at 3 m/s.
ShotSpec rail_lateral(double duration) {
  ShotSpec shot;
  shot.type = ShotType::Lateral;
  shot.st_type = StType::Virtual;
  shot.duration = duration;
  shot.rt_path = {{0, 0, 0}, {80, 0, 0}};
  shot.rt_speed = 3.0;
  shot.params.y_0 = -15;
  shot.params.z_0 = 4;
  return shot;
}

TEST(ShotClosedLoop, ARunUpPutsTheDroneOnAMovingReferenceFromTheShotsFirstInstant) {
  // Lateral at 3 m/s. From rest at the start pose the drone lags by up to v^2 / 2a + v * 0.3 s (the
  // vehicle's lag) ~ 2 m before it catches up (measured: 1.78 m); with a 3 s run-up from the run-up
  // pose (shot tau -1.5 s, 4.5 m back along the rail) it stays within 0.25 m from tau = 0 on (0.19 m).
  const ShotSpec shot = rail_lateral(10);
  const ShotRun from_rest = fly(shot, Vec3(0, -15, 4));
  const ShotRun flying = fly(shot, Vec3(-4.5, -15, 4), 3.0);
  EXPECT_GT(from_rest.position_max_from_start, 1.0);
  EXPECT_LT(flying.position_max_from_start, 0.25);
  EXPECT_LT(flying.position_rms, 0.05);
}

TEST(ShotClosedLoop, LateralShotTracksTheIdealReferenceAndPointsAtTheRt) {
  const ShotRun r = fly(rail_lateral(20), Vec3(0, -15, 4));
  EXPECT_LT(r.position_rms, 0.3);
  EXPECT_LT(r.pointing_rms_deg, 1.0);
}

TEST(ShotClosedLoop, GivingWayTheCameraKeepsPointingAtTheTargetFromWhereTheDroneIs) {
  // Arrange: the lateral (15 m from the rail, 4 m up) taken over for 3 s of the shot, flown 2 m/s
  // towards the rail: about 6 m off its reference, which seen from the reference would put the camera
  // about 20 degrees off the RT.
  const auto give_way = [](double tau) -> std::optional<Vec3> {
    if (tau > 4.0 && tau < 7.0) return Vec3(3, 2, 0);  // keeping up with the rail's 3 m/s
    return std::nullopt;
  };
  // Act
  const ShotRun r = fly(rail_lateral(20), Vec3(0, -15, 4), 0.0, give_way);
  // Assert: off its reference, the drone still points at the RT, from where it is.
  EXPECT_GT(r.position_rms, 1.0);
  EXPECT_LT(r.pointing_rms_deg, 1.0);
}

TEST(ShotClosedLoop, StaticShotHoldsAndFollowsPanTiltRamps) {
  ShotSpec shot;
  shot.type = ShotType::Static;
  shot.st_type = StType::None;
  shot.duration = 20;
  shot.rt_path = {{30, 0, 0}};
  shot.params = {.pan_s = -40, .tilt_s = 20, .pan_e = 40, .tilt_e = 30, .z_0 = 15};
  const ShotRun r = fly(shot, Vec3(30, 0, 15));
  EXPECT_LT(r.position_rms, 0.3);
  EXPECT_LT(r.pointing_rms_deg, 1.0);
}

TEST(ShotExecutor, ReportsTheRealStartAtTheScheduledTimeAndDoneAtTheEnd) {
  ExecutorSettings settings;
  ShotExecutor exec(settings);
  VehicleState st;
  st.flight_state = FlightState::FlyingAuto;
  Mat3 cam = Mat3::Identity();
  const TargetTracks no_targets;
  Inputs in{st, cam, no_targets, false, true};
  PlannedAction action;
  action.index = 4;
  action.kind = ActionKind::Shoot;
  action.shot.type = ShotType::Static;
  action.shot.duration = 5;
  action.shot.rt_path = {{0, 0, 0}};
  ExecutorOutputs out;
  exec.on_order({9, ExecutorOrderKind::StartShot, action, 10.0}, in, 9.0, out);
  std::vector<ExecutorReport> reports;
  for (double t = 9.0; t < 16.0; t += 0.02) {
    out = ExecutorOutputs{};
    exec.step(in, t, out);
    if (out.report) reports.push_back(*out.report);
  }
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_EQ(reports[0].state, ActionState::Running);
  EXPECT_NEAR(reports[0].start_time, 10.0, 0.021);
  EXPECT_EQ(reports[1].state, ActionState::Done);
  EXPECT_NEAR(reports[1].end_time, 15.0, 0.021);
  EXPECT_EQ(reports[1].action_index, 4u);
}

// A static shot over the origin, for tests of the executor's bookkeeping rather than its flying.
PlannedAction static_shot(double duration) {
  PlannedAction action;
  action.kind = ActionKind::Shoot;
  action.shot.type = ShotType::Static;
  action.shot.duration = duration;
  action.shot.rt_path = {{0, 0, 0}};
  return action;
}

TEST(ShotExecutor, TheCameraRecordsExactlyTheShotWithTheFramingsZoomAndTheHostsSettings) {
  ExecutorSettings settings;
  settings.iso = 400;
  settings.white_balance = WhiteBalance::Cloudy;
  ShotExecutor exec(settings);
  VehicleState st;
  st.flight_state = FlightState::FlyingAuto;
  const Mat3 cam = Mat3::Identity();
  const TargetTracks no_targets;
  const Inputs in{st, cam, no_targets, false, true};
  PlannedAction action = static_shot(2);
  action.shot.id = "wide";
  action.shot.framing = Framing::Medium;
  ExecutorOutputs out;
  exec.on_order({1, ExecutorOrderKind::StartShot, action, 1.0}, in, 0.0, out);
  std::vector<std::pair<double, CameraRequest>> requests;
  for (double t = 0; t < 4.0; t += 0.02) {
    out = ExecutorOutputs{};
    exec.step(in, t, out);
    if (out.camera) requests.emplace_back(t, *out.camera);
  }
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_NEAR(requests[0].first, 1.0, 0.021);  // on at the shot's start ...
  EXPECT_TRUE(requests[0].second.recording);
  EXPECT_EQ(requests[0].second.shot_id, "wide");
  EXPECT_DOUBLE_EQ(requests[0].second.zoom, framing_zoom(Framing::Medium));
  EXPECT_EQ(requests[0].second.iso, 400u);
  EXPECT_EQ(requests[0].second.white_balance, WhiteBalance::Cloudy);
  EXPECT_NEAR(requests[1].first, 3.0, 0.021);  // ... off at its end
  EXPECT_FALSE(requests[1].second.recording);
}

TEST(ShotExecutor, TheSameOrderReplayedIsIgnoredNotRestarted) {
  // The order topic is durable: a late-matching reader can see the order it already runs once more.
  ShotExecutor exec(ExecutorSettings{});
  VehicleState st;
  st.flight_state = FlightState::FlyingAuto;
  const Mat3 cam = Mat3::Identity();
  const TargetTracks no_targets;
  const Inputs in{st, cam, no_targets, false, true};
  const PlannedAction action = static_shot(5);
  ExecutorOutputs out;
  exec.on_order({3, ExecutorOrderKind::StartShot, action, 0.0}, in, 0.0, out);
  out = ExecutorOutputs{};
  exec.on_order({3, ExecutorOrderKind::StartShot, action, 0.0}, in, 2.0, out);
  EXPECT_FALSE(out.report.has_value());  // no "cancelled, replaced by a new order"
  out = ExecutorOutputs{};
  exec.on_order({4, ExecutorOrderKind::Stop, action, 0.0}, in, 2.5, out);
  ASSERT_TRUE(out.report.has_value());
  EXPECT_EQ(out.report->state, ActionState::Cancelled);
}

}  // namespace
}  // namespace cf::executor

namespace cf::executor {
namespace {

struct ShotCase {
  const char* name;
  ShotSpec shot;
  bool check_pointing;
};

ShotSpec base(ShotType type, StType st, std::vector<Vec3> path, double speed, double duration = 20) {
  ShotSpec s;
  s.type = type;
  s.st_type = st;
  s.duration = duration;
  s.rt_path = std::move(path);
  s.rt_speed = speed;
  return s;
}

std::vector<ShotCase> every_shot_type() {
  std::vector<ShotCase> out;
  ShotSpec s = base(ShotType::Static, StType::Virtual, {{0, 0, 0}, {40, 0, 0}}, 2.0);  // hovers, films the moving RT
  s.params.z_0 = 12;
  out.push_back({"static_virtual", s, true});
  s = base(ShotType::FlyThrough, StType::None, {{0, 0, 0}, {60, 0, 0}}, 2.5);
  s.params = {.pan_s = -20, .tilt_s = 10, .pan_e = 20, .tilt_e = 20, .z_0 = 6};
  out.push_back({"fly_through", s, true});
  s = base(ShotType::Elevator, StType::Virtual, {{10, 0, 0}}, 0.0);
  s.params.z_s = 3, s.params.z_e = 15;
  out.push_back({"elevator", s, false});  // camera straight down at the RT below: pointing is degenerate
  s = base(ShotType::Chase, StType::Virtual, {{0, 0, 0}, {100, 0, 0}}, 3.0);
  s.params.x_s = -15, s.params.x_e = -8, s.params.z_0 = 4;
  out.push_back({"chase", s, true});
  s = base(ShotType::Lead, StType::Virtual, {{0, 0, 0}, {100, 0, 0}}, 3.0);
  s.params.x_s = 10, s.params.x_e = 15, s.params.z_0 = 3;
  out.push_back({"lead", s, true});
  s = base(ShotType::Flyby, StType::Virtual, {{0, 0, 0}, {100, 0, 0}}, 2.0);
  s.params.x_s = -10, s.params.x_e = 10, s.params.y_0 = 8, s.params.z_0 = 4;
  out.push_back({"flyby", s, true});
  s = base(ShotType::Lateral, StType::Virtual, {{0, 0, 0}, {100, 0, 0}}, 3.0);
  s.params.y_0 = -12, s.params.z_0 = 3;
  out.push_back({"lateral", s, true});
  s = base(ShotType::Establish, StType::Virtual, {{0, 0, 0}, {100, 0, 0}}, 2.0);
  s.params.x_s = 40, s.params.x_e = 12, s.params.z_s = 20, s.params.z_e = 5;
  out.push_back({"establish", s, true});
  s = base(ShotType::Orbit, StType::Virtual, {{20, 20, 0}}, 0.0, 30);
  s.params.r_0 = 15, s.params.azimuth_s = -90, s.params.angular_speed = 6, s.params.z_0 = 8;
  out.push_back({"orbit", s, true});
  return out;
}

class EveryShotType : public ::testing::TestWithParam<ShotCase> {};

TEST_P(EveryShotType, TracksItsIdealReferenceOnVirtualTraj) {
  const ShotCase& c = GetParam();
  const ShotGeometry g(c.shot);
  const VirtualTrajectory rt(c.shot);
  const RtFrame f0 = rt.frame_at(0);
  const Vec3 start = g.reference(f0, f0, 0, f0.origin).position;
  const ShotRun r = fly(c.shot, start);
  EXPECT_LT(r.position_rms, 0.3) << c.name;
  if (c.check_pointing) {
    EXPECT_LT(r.pointing_rms_deg, 1.0) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Shots, EveryShotType, ::testing::ValuesIn(every_shot_type()),
                         [](const ::testing::TestParamInfo<ShotCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

}  // namespace
}  // namespace cf::executor

namespace cf::executor {
namespace {

// Flies a shot whose RT/ST is an actual target moving at `speed` east along y = target_y from x = 0,
// with perfect estimates at 20 Hz; returns the drone's states after the shot started.
struct TargetRun {
  std::vector<VehicleState> states;
  std::vector<double> times;
  std::optional<ExecutorReport> end;
};

TargetRun fly_with_target(const ShotSpec& shot, const Vec3& start, double speed, double target_y,
                          double lose_target_at = 1e9, double target_x0 = 0.0, double start_time = 1.0) {
  ShotExecutor exec(ExecutorSettings{});
  LoopVehicle veh;
  veh.state.position = start;
  veh.state.flight_state = FlightState::FlyingAuto;
  TargetTracks tracks;
  Inputs in{veh.state, veh.camera, tracks, false, true};
  PlannedAction action;
  action.kind = ActionKind::Shoot;
  action.shot = shot;
  ExecutorOutputs out;
  TargetRun run;
  const double dt = 0.02;
  auto target_at = [&](double t) { return Vec3(target_x0 + speed * std::max(0.0, t - 1.0), target_y, 0); };
  tracks["boat"] = {target_at(0), Vec3::Zero(), 0.0, false};
  exec.on_order({1, ExecutorOrderKind::StartShot, action, start_time}, in, 0.0, out);
  for (double t = 0; t < 1.0 + shot.duration + 0.1; t += dt) {
    if (t < lose_target_at && std::fmod(t, 0.05) < dt)
      tracks["boat"] = {target_at(t), Vec3(t > 1.0 ? speed : 0, 0, 0), t, false};
    out = ExecutorOutputs{};
    exec.step(in, t, out);
    veh.step(out, dt);
    if (out.report && out.report->state != ActionState::Running) run.end = out.report;
    if (t > 1.0) run.states.push_back(veh.state), run.times.push_back(t);
    if (run.end) break;
  }
  return run;
}

// A lateral 12 m to the right of, and 3 m above, the target "boat" (actual-target RT, real ST).
ShotSpec boat_lateral(double duration) {
  ShotSpec s;
  s.id = "boat-lateral";
  s.type = ShotType::Lateral;
  s.st_type = StType::Real;
  s.st_target = "boat";
  s.rt_mode = RtMode::ActualTarget;
  s.rt_target = "boat";
  s.duration = duration;
  s.params.y_0 = -12, s.params.z_0 = 3;
  return s;
}

TEST(ShotWithTarget, VirtualPathRtMovesAlongTheRailAtTheTargetsSpeed) {
  // Rail along y = 0; the target runs at 1.7 m/s along y = 6 (beside the rail); lateral at 10 m.
  ShotSpec s;
  s.type = ShotType::Lateral;
  s.st_type = StType::Real;
  s.st_target = "boat";
  s.rt_mode = RtMode::VirtualPath;
  s.rt_target = "boat";
  s.rt_path = {{0, 0, 0}, {100, 0, 0}};
  s.duration = 20;
  s.params.y_0 = -10, s.params.z_0 = 4;
  const TargetRun r = fly_with_target(s, Vec3(0, -10, 4), 1.7, 6.0);
  ASSERT_TRUE(r.end && r.end->state == ActionState::Done);
  // After settling: drone speed = target speed, on the rail's offset line (y = -10), not the target's.
  const auto& mid = r.states[r.states.size() / 2];
  EXPECT_NEAR(mid.velocity.x(), 1.7, 0.05);
  EXPECT_NEAR(mid.position.y(), -10.0, 0.1);
  EXPECT_NEAR(mid.position.x(), 1.7 * (r.times[r.states.size() / 2] - 1.0), 0.5);
}

TEST(ShotWithTarget, ActualTargetLateralKeepsItsOffsetFromTheTarget) {
  const ShotSpec s = boat_lateral(20);
  const TargetRun r = fly_with_target(s, Vec3(0, 20 - 12, 3), 2.5, 20.0);
  ASSERT_TRUE(r.end && r.end->state == ActionState::Done);
  for (std::size_t i = r.states.size() / 3; i < r.states.size(); i += 50) {
    const Vec3 target(2.5 * (r.times[i] - 1.0), 20.0, 0);
    EXPECT_NEAR(r.states[i].position.y(), 8.0, 0.2);  // 12 m to the target's right
    EXPECT_NEAR(r.states[i].position.x() - target.x(), 0.0, 0.3);
  }
}

TEST(ShotWithTarget, ChainedShotWhoseFirstStepIsPastItsStartKeepsToTheTarget) {
  // A shot that follows another starts "now": its first control step already has tau > 0. The RT
  // smoother must start at the target, 500 m from the origin, not at the origin.
  const ShotSpec s = boat_lateral(10);
  const TargetRun r = fly_with_target(s, Vec3(500, 8, 3), 2.0, 20.0, 1e9, /*target_x0=*/500.0, /*start_time=*/-0.05);
  ASSERT_TRUE(r.end && r.end->state == ActionState::Done);
  for (const auto& st : r.states) EXPECT_LT((st.position - Vec3(500, 8, 3)).head<1>().norm(), 25.0);
  EXPECT_GT(r.states.back().position.x(), 505.0);  // moved with the boat
}

// A lateral 12 m beside a boat already under way east at 3 m/s (y = 20), scheduled to start at t = 5 s:
// the worst distance from the ideal reference (the boat's true position and offset) from tau = 0 on.
double worst_from_start_on_a_moving_boat(double run_up) {
  ShotExecutor exec(ExecutorSettings{});
  LoopVehicle veh;
  constexpr double kStart = 5.0, kSpeed = 3.0;
  auto boat = [&](double t) { return Vec3(kSpeed * t, 20, 0); };
  // At rest where the plan sends it: the run-up pose (shot tau -run_up / 2), or the start pose.
  veh.state.position = boat(kStart - run_up / 2) + Vec3(0, -12, 3);
  veh.state.flight_state = FlightState::FlyingAuto;
  TargetTracks tracks;
  Inputs in{veh.state, veh.camera, tracks, false, true};
  PlannedAction action;
  action.kind = ActionKind::Shoot;
  action.shot = boat_lateral(6);
  action.run_up = run_up;
  ExecutorOutputs out;
  tracks["boat"] = {boat(0), Vec3(kSpeed, 0, 0), 0.0, false};
  exec.on_order({1, ExecutorOrderKind::StartShot, action, kStart}, in, 0.0, out);
  double worst = 0.0;
  for (double t = 0; t < kStart + 6.0; t += 0.02) {
    tracks["boat"] = {boat(t), Vec3(kSpeed, 0, 0), t, false};
    out = ExecutorOutputs{};
    exec.step(in, t, out);
    veh.step(out, 0.02);
    if (t + 0.02 >= kStart) worst = std::max(worst, (veh.state.position - boat(t + 0.02) - Vec3(0, -12, 3)).norm());
  }
  return worst;
}

TEST(ShotWithTarget, ARunUpOnATargetUnderWayReachesTheStartWithIt) {
  // Arrange, act: from rest at the start pose the drone waits where the shot begins (where the boat will
  // be then, not where it is), and lags by v^2 / 2a + v * 0.3 s ~ 2 m once it sets off; with a 3 s
  // run-up it is under way with the boat at tau = 0.
  const double from_rest = worst_from_start_on_a_moving_boat(0.0);
  const double flying = worst_from_start_on_a_moving_boat(3.0);
  // Assert
  EXPECT_GT(from_rest, 1.0);
  EXPECT_LT(from_rest, 3.0);
  EXPECT_LT(flying, 0.3);
}

TEST(ShotWithTarget, LostTargetIsHeldThenTheShotStopsWithAReason) {
  const ShotSpec s = boat_lateral(30);
  const TargetRun r = fly_with_target(s, Vec3(0, 8, 3), 2.0, 20.0, /*lose_target_at=*/6.0);
  ASSERT_TRUE(r.end.has_value());
  EXPECT_EQ(r.end->state, ActionState::Failed);
  EXPECT_NE(r.end->reason.find("lost its target 'boat'"), std::string::npos) << r.end->reason;
  EXPECT_NEAR(r.end->end_time, 6.0 + ExecutorSettings{}.target_hold_time, 0.1);  // held for 3 s first
}

}  // namespace
}  // namespace cf::executor

namespace cf::executor {
namespace {

TEST(GoToBehaviour, PointsTheCameraAtTheNextShotsFirstFramingOnTheWay) {
  ShotExecutor exec(ExecutorSettings{});
  LoopVehicle veh;
  veh.state.position = Vec3(0, 0, 10);
  veh.state.flight_state = FlightState::FlyingAuto;
  const TargetTracks none;
  Inputs in{veh.state, veh.camera, none, false, true};
  PlannedAction go;
  go.kind = ActionKind::GoTo;
  go.navigation.waypoints = {{50, 0, 10}};
  go.navigation.look_at = Vec3(0, -40, 0);  // behind-right of the direction of travel, below
  ExecutorOutputs out;
  exec.on_order({1, ExecutorOrderKind::Navigate, go, 0}, in, 0.0, out);
  for (double t = 0; t < 3.0; t += 0.02) {
    out = ExecutorOutputs{};
    exec.step(in, t, out);
    veh.step(out, 0.02);  // the vehicle layer flies the go-to; here only the gimbal rates matter
  }
  const Vec3 los = Vec3(0, -40, 0) - veh.state.position;
  EXPECT_LT(rad2deg(angle_between(veh.camera.col(0), los)), 1.0);
}

}  // namespace
}  // namespace cf::executor

namespace cf::executor {
namespace {

// A static shot 40 m south of a boat moving east at 2 m/s from x = -20; its GPS estimate is 3 m off to
// the east, across the line of sight (3 * cos(az) / d: 3.3 deg at the ends, 4.3 deg in the middle); the
// camera (when `seen`) reports the true line of sight at 10 Hz, 0.1 s late. Returns the camera's pointing error (deg)
// against the true boat, sampled every step.
// A static shot 5 m above (0, -40) filming the real ST "boat", sensed as `source`.
PlannedAction film_the_boat(TargetSource source, double duration) {
  PlannedAction action;
  action.kind = ActionKind::Shoot;
  action.shot.type = ShotType::Static;
  action.shot.duration = duration;
  action.shot.rt_path = {{0, -40, 0}};
  action.shot.rt_heading_deg = 90;
  action.shot.params.z_0 = 5;
  action.shot.st_type = StType::Real;
  action.shot.st_target = "boat";
  action.shot.st_source = source;
  return action;
}

struct Pointing {
  std::vector<double> errors;      // deg, every step
  std::vector<std::string> notes;  // the executor's notes for the log
};

// `seen(exposure)`: the boat is in the image; `images(t)`: the detector delivers images at t.
Pointing point_at_boat(
    TargetSource source, const std::function<bool(double)>& seen, const ExecutorSettings& settings = {},
    const std::function<bool(double)>& images = [](double) { return true; }) {
  ShotExecutor exec(settings);
  LoopVehicle veh;
  veh.state.position = Vec3(0, -40, 5);
  veh.state.yaw = kPi / 2;
  veh.state.flight_state = FlightState::FlyingAuto;
  veh.camera = level_look_rotation(Vec3(0, 40, -5), kPi / 2);
  TargetTracks tracks;
  VisualFix vision;
  Inputs in{veh.state, veh.camera, tracks, false, true, &vision};
  const PlannedAction action = film_the_boat(source, 20);
  ExecutorOutputs out;
  const auto boat = [](double t) { return Vec3(-20 + 2 * t, 0, 0); };
  tracks["boat"] = {boat(0) + Vec3(3, 0, 0), Vec3(2, 0, 0), 0.0, false};
  exec.on_order({1, ExecutorOrderKind::StartShot, action, 0.0}, in, 0.0, out);
  Pointing result;
  const double dt = 0.02;
  for (double t = 0; t < 20.5; t += dt) {
    tracks["boat"] = {boat(t) + Vec3(3, 0, 0), Vec3(2, 0, 0), t, false};
    if (images(t) && std::fmod(t, 0.1) < dt) {  // each image, blob or none, arrives 0.1 s after its exposure
      const double exposure = t - 0.1;
      vision = VisualFix{exposure, veh.state.position, {}};
      if (seen(exposure)) vision.blobs.push_back({(boat(exposure) - veh.state.position).normalized(), 0.95, 300});
    }
    out = ExecutorOutputs{};
    exec.step(in, t, out);
    veh.step(out, dt);
    result.errors.push_back(rad2deg(angle_between(veh.camera.col(0), boat(t + dt) - veh.state.position)));
    result.notes.insert(result.notes.end(), out.notes.begin(), out.notes.end());
  }
  return result;
}

double rms_over(const std::vector<double>& e, double from, double to) {
  double sq = 0;
  int n = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const double t = static_cast<double>(i) * 0.02;
    if (t >= from && t < to) {
      sq += e[i] * e[i];
      ++n;
    }
  }
  return std::sqrt(sq / n);
}

TEST(ShotWithVision, GpsFindsTheTargetVisionPointsAtItAndGpsTakesOverWhileItIsHidden) {
  const auto gps_only = point_at_boat(TargetSource::Gps, [](double) { return false; }).errors;
  const auto combined = point_at_boat(TargetSource::GpsVisual, [](double t) { return t < 8.0 || t >= 10.0; });
  EXPECT_GT(rms_over(gps_only, 2, 8), 3.3);           // the GPS bias, all the way
  EXPECT_LT(rms_over(combined.errors, 2, 8), 0.5);    // vision removes it
  EXPECT_GT(rms_over(combined.errors, 9, 10), 3.3);   // hidden 8..10 s: back on the GPS estimate
  EXPECT_LT(rms_over(combined.errors, 11, 20), 0.5);  // seen again: recovered within 1 s
  // The log says when: the first image without the boat (exposed at 8.0 s) arrives at 8.1 s; the first
  // with it again (exposed at 10.0 s) at 10.1 s (on the 0.02 s step grid). Vision: 18 s of 20 s = 90 %.
  ASSERT_EQ(combined.notes.size(), 3U);
  EXPECT_EQ(combined.notes[0],
            "shot : vision does not see 'boat' at t=8.12 s (no blob in the image): GPS points the camera");
  EXPECT_EQ(combined.notes[1], "shot : vision sees 'boat' again at t=10.12 s");
  EXPECT_EQ(combined.notes[2], "shot : vision pointed the camera 90 % of the shot");
}

TEST(ShotWithVision, WhenImagesStopComingGpsTakesOverAfterTheTimeout) {
  // The detector stops at 8 s (its last image, on the 0.02 s step grid, was exposed at 7.82 s): after
  // the timeout (1 s) the GPS estimate points the camera again.
  const auto r = point_at_boat(
      TargetSource::GpsVisual, [](double) { return true; }, ExecutorSettings{}, [](double t) { return t < 8.0; });
  EXPECT_LT(rms_over(r.errors, 2, 8), 0.5);
  EXPECT_GT(rms_over(r.errors, 10, 20), 3.3);
  ASSERT_GE(r.notes.size(), 1U);
  EXPECT_NE(r.notes[0].find("vision does not see 'boat' at t=8.84 s"), std::string::npos) << r.notes[0];
  EXPECT_NE(r.notes[0].find("(the newest image is 1.02 s old)"), std::string::npos) << r.notes[0];
}

TEST(ShotWithVision, WithVisionDisabledGpsPointsTheCameraThoughTheTargetIsSeen) {
  ExecutorSettings settings;
  settings.vision_enabled = false;
  const auto r = point_at_boat(
      TargetSource::GpsVisual, [](double) { return true; }, settings);
  EXPECT_GT(rms_over(r.errors, 2, 8), 3.3);  // the GPS bias stays
  EXPECT_TRUE(r.notes.empty());
}

TEST(ShotWithVision, ABlobFarFromTheGpsEstimateIsNotTheTarget) {
  // Another target 30 deg away is the only blob in view: the camera stays on the GPS estimate.
  ShotExecutor exec(ExecutorSettings{});
  LoopVehicle veh;
  veh.state.position = Vec3(0, -40, 5);
  veh.state.flight_state = FlightState::FlyingAuto;
  TargetTracks tracks{{"boat", {Vec3(0, 0, 0), Vec3::Zero(), 0.0, false}}};
  VisualFix vision{
      0.0, Vec3(0, -40, 5), {{Vec3(std::sin(deg2rad(30.0)), std::cos(deg2rad(30.0)), 0).normalized(), 0.99, 500}}};
  Inputs in{veh.state, veh.camera, tracks, false, true, &vision};
  const PlannedAction action = film_the_boat(TargetSource::GpsVisual, 10);
  ExecutorOutputs out;
  exec.on_order({1, ExecutorOrderKind::StartShot, action, 0.0}, in, 0.0, out);
  for (double t = 0; t < 4.0; t += 0.02) {
    tracks["boat"].stamp = t;
    vision.stamp = t;
    out = ExecutorOutputs{};
    exec.step(in, t, out);
    veh.step(out, 0.02);
  }
  EXPECT_LT(rad2deg(angle_between(veh.camera.col(0), Vec3(0, 0, 0) - veh.state.position)), 1.0);
}

}  // namespace
}  // namespace cf::executor

namespace cf::executor {
namespace {

// East 10 m to A, on to B with a gentle 11 deg turn, then back west to C: a turn of 169 deg.
TEST(GoToBehaviour, FliesGentleCornersThroughAndStopsAtSharpOnes) {
  // Arrange
  GoToBehaviour go(
      [] {
        PlannedAction a;
        a.kind = ActionKind::GoTo;
        a.navigation.waypoints = {{10, 0, 10}, {20, 2, 10}, {10, 2, 10}};
        a.navigation.speed = 4.0;
        return a;
      }(),
      ExecutorSettings{});
  LoopVehicle veh;
  veh.state.position = Vec3(0, 0, 10);
  veh.state.flight_state = FlightState::FlyingAuto;
  const TargetTracks none;
  Inputs in{veh.state, veh.camera, none, false, false};
  ExecutorOutputs out;
  go.activate(in, 0.0, out);
  ASSERT_TRUE(out.vehicle);
  EXPECT_EQ(out.vehicle->target, Vec3(10, 0, 10));
  auto target_after = [&](const Vec3& position, const Vec3& velocity) -> std::optional<Vec3> {
    veh.state.position = position;
    veh.state.velocity = velocity;
    out = ExecutorOutputs{};
    (void)go.run(in, 1.0, 0.02, out);
    return out.vehicle ? std::optional<Vec3>(out.vehicle->target) : std::nullopt;
  };
  // Act + Assert: 1.5 m before A at full speed (inside the 2 m corner radius): on to B without stopping.
  EXPECT_EQ(target_after({8.5, 0, 10}, {4, 0, 0}), std::optional<Vec3>(Vec3(20, 2, 10)));
  // 1.5 m before B, still fast: B is a sharp turn, so it is not left yet ...
  EXPECT_EQ(target_after({18.5, 1.7, 10}, {4, 0.8, 0}), std::nullopt);
  // ... only once the drone has stopped there.
  EXPECT_EQ(target_after({19.8, 2, 10}, {0.1, 0, 0}), std::optional<Vec3>(Vec3(10, 2, 10)));
}

}  // namespace
}  // namespace cf::executor
