#include "cf/report/report.hpp"

#include <gtest/gtest.h>

namespace cf::report {
namespace {

ShotSpec lateral() {
  ShotSpec s;
  s.id = "lat";
  s.type = ShotType::Lateral;
  s.st_type = StType::Virtual;
  s.duration = 10;
  s.rt_path = {{0, 0, 0}, {100, 0, 0}};
  s.rt_speed = 2;
  s.params.y_0 = -10;
  s.params.z_0 = 5;
  return s;
}

// A drone flying the lateral exactly, camera looking at the RT; optionally offset.
std::vector<DroneSample> flown(double start, const Vec3& offset) {
  std::vector<DroneSample> out;
  for (double t = start; t <= start + 10; t += 0.1) {
    DroneSample s;
    s.t = t;
    const double x = 2 * (t - start);
    s.p = Vec3(x, -10, 5) + offset;
    const Vec3 los = Vec3(x, 0, 0) - s.p;
    s.camera = Quat(level_look_rotation(los, 0));
    out.push_back(s);
  }
  return out;
}

TEST(ShotMetrics, PerfectFlightHasNoError) {
  const Truth truth;
  const ShotMetrics m = shot_metrics(lateral(), flown(20, Vec3::Zero()), truth, 20, 30, 2);
  EXPECT_GT(m.samples, 90u);
  EXPECT_NEAR(m.position_error_rms, 0.0, 1e-9);
  EXPECT_NEAR(m.pointing_error_rms_deg, 0.0, 1e-6);
}

TEST(ShotMetrics, ConstantOffsetShowsAsItsLength) {
  const Truth truth;
  const ShotMetrics m = shot_metrics(lateral(), flown(20, Vec3(0.3, 0.4, 0)), truth, 20, 30, 2);
  EXPECT_NEAR(m.position_error_rms, 0.5, 1e-9);
  EXPECT_NEAR(m.position_error_max, 0.5, 1e-9);
  EXPECT_NEAR(m.pointing_error_rms_deg, 0.0, 1e-6);  // it still looks at the RT
}

TEST(ShotMetrics, PointingErrorBySecondShowsWhenTheCameraWasOff) {
  auto samples = flown(20, Vec3::Zero());
  for (auto& s : samples) {
    const double tau = s.t - 20;
    if (tau >= 4.0 && tau < 5.0)
      s.camera = s.camera * Quat(Eigen::AngleAxisd(deg2rad(2.0), Vec3::UnitZ()));  // 2 deg off its axis
  }
  const ShotMetrics m = shot_metrics(lateral(), samples, Truth{}, 20, 30, 2);
  ASSERT_GE(m.pointing_error_by_second_deg.size(), 10u);
  EXPECT_NEAR(m.pointing_error_by_second_deg[4], 2.0, 1e-6);
  EXPECT_NEAR(m.pointing_error_by_second_deg[3], 0.0, 1e-6);
  EXPECT_NEAR(m.pointing_error_by_second_deg[5], 0.0, 1e-6);
}

TEST(ShotMetrics, TheDirectorsHoldAndTheSettleAfterItAreLeftOutOfThePointingOnly) {
  // Arrange: the camera 30 deg off while held by hand over [24, 25] of a shot [20, 30]; 2 s of settling.
  auto samples = flown(20, Vec3::Zero());
  for (auto& s : samples) {
    if (s.t >= 24.0 && s.t <= 25.0) s.camera = s.camera * Quat(Eigen::AngleAxisd(deg2rad(30.0), Vec3::UnitZ()));
  }
  // Act
  const ShotMetrics held = shot_metrics(lateral(), samples, Truth{}, 20, 30, 2, {{24.0, 25.0}});
  const ShotMetrics not_held = shot_metrics(lateral(), samples, Truth{}, 20, 30, 2);
  // Assert: with the span, no pointing error at all; the samples of [24, 27] (31 at 10 Hz) counted apart.
  EXPECT_NEAR(held.pointing_error_rms_deg, 0.0, 1e-6);
  EXPECT_NEAR(held.pointing_error_max_deg, 0.0, 1e-6);
  EXPECT_NEAR(static_cast<double>(held.by_hand_samples), 31.0, 1.0);
  EXPECT_EQ(held.samples, not_held.samples);
  EXPECT_NEAR(not_held.pointing_error_max_deg, 30.0, 1e-6);
  EXPECT_NEAR(held.position_error_rms, not_held.position_error_rms, 1e-12);
}

TEST(Report, TheDistanceFlownIsThePathNotTheHoversJitter) {
  // Arrange: drone "a" flies 10 m east in 10 s, then hovers 100 s with 1 mm of jitter, 50 rows a second.
  Mission mission;
  mission.id = "m";
  mission.drones.resize(1);
  mission.drones[0].id = "a";
  Truth truth;
  for (int i = 0; i <= 5500; ++i) {
    DroneSample s;
    s.t = 0.02 * i;
    s.p = s.t < 10.0 ? Vec3(s.t, 0, 10) : Vec3(10.0 + (i % 2 == 0 ? 0.001 : -0.001), 0, 10);
    truth.drones["a"].push_back(s);
  }
  // Act
  const auto report = build_report(mission, nlohmann::json::object(), truth, RunInfo{});
  // Assert: 10 m (every 0.2 m step of the flight), not 10 m + 5000 rows x 2 mm.
  ASSERT_TRUE(report);
  EXPECT_NEAR((*report)["drones"][0]["distance_m"].get<double>(), 10.0, 0.21);
}

Mission drones_a_and_b() {
  Mission m;
  m.drones.resize(2);
  m.drones[0].id = "a";
  m.drones[1].id = "b";
  return m;
}

TEST(MinSeparation, OnlyAirborneDronesCount) {
  const Mission m = drones_a_and_b();
  Truth truth;
  for (double t = 0; t < 3; t += 1) {
    DroneSample a, b;
    a.t = b.t = t;
    a.p = Vec3(0, 0, t < 1 ? 0 : 10);  // on the ground at t = 0, 1 m from b
    b.p = Vec3(1 + t, 0, t < 1 ? 0 : 10);
    truth.drones["a"].push_back(a);
    truth.drones["b"].push_back(b);
  }
  const auto [d, when] = min_separation(truth, m);
  EXPECT_NEAR(d, 2.0, 1e-9);
  EXPECT_NEAR(when, 1.0, 1e-9);
}

TEST(ConflictReport, AddsTheTrueClosestDistanceAndTheShotTimeFlownUnderAvoidance) {
  // Arrange: a and b pass each other on parallel lines 4 m apart, closest at t = 10; the log has their
  // conflict from 8 to 11 s; a's shot runs 5-20 s, b's 10.5-30 s.
  const Mission m = drones_a_and_b();
  Truth truth;
  for (double t = 0; t <= 20; t += 0.5) {
    DroneSample a, b;
    a.t = b.t = t;
    a.p = Vec3(2 * (t - 10), 0, 10);
    b.p = Vec3(-2 * (t - 10), 4, 10);
    truth.drones["a"].push_back(a);
    truth.drones["b"].push_back(b);
  }
  const nlohmann::json log = {
      {"conflicts", {{{"drones", {"a", "b"}}, {"start", 8.0}, {"end", 11.0}, {"avoided", true}}}},
      {"actions",
       {{{"drone", "a"}, {"kind", "shoot"}, {"id", "s1"}, {"start", 5.0}, {"end", 20.0}},
        {{"drone", "b"}, {"kind", "shoot"}, {"id", "s2"}, {"start", 10.5}, {"end", 30.0}},
        {{"drone", "b"}, {"kind", "go-to"}, {"id", "g"}, {"start", 0.0}, {"end", 10.5}}}}};
  // Act
  const auto conflicts = conflict_report(m, log, truth, 1.0);
  // Assert
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_NEAR(conflicts[0]["min_distance_m"].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(conflicts[0]["min_distance_time_s"].get<double>(), 10.0, 1e-9);
  EXPECT_NEAR(conflicts[0]["shot_time_lost_s"]["a"].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(conflicts[0]["shot_time_lost_s"]["b"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(conflicts[0]["shots"], nlohmann::json({"s1", "s2"}));
}

TEST(ConflictReport, OnlyTheDroneThatAvoidedLosesShotTime) {
  // Arrange: the same conflict, but only b warned (from 8 to 9.5 s): a was shooting and had the way.
  const Mission m = drones_a_and_b();
  Truth truth;
  const nlohmann::json log = {
      {"conflicts",
       {{{"drones", {"a", "b"}}, {"start", 8.0}, {"end", 11.0}, {"avoided", true}, {"avoiding", {{"b", {8.0, 9.5}}}}}}},
      {"actions",
       {{{"drone", "a"}, {"kind", "shoot"}, {"id", "s1"}, {"start", 5.0}, {"end", 20.0}},
        {{"drone", "b"}, {"kind", "shoot"}, {"id", "s2"}, {"start", 9.0}, {"end", 30.0}}}}};
  // Act
  const auto conflicts = conflict_report(m, log, truth, 1.0);
  // Assert: a lost nothing; b lost the half second of its own shot it spent avoiding.
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_DOUBLE_EQ(conflicts[0]["shot_time_lost_s"]["a"].get<double>(), 0.0);
  EXPECT_NEAR(conflicts[0]["shot_time_lost_s"]["b"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(conflicts[0]["shots"], nlohmann::json({"s2"}));
}

TEST(ConflictReport, AFlownConflictIsPredictedWhenThePlanHadThePairCloseWithinTheHorizonAndSlack) {
  // Arrange: three flown conflicts of a and b; the plan foresaw a and b closer than the separation from
  // 20 to 22 s. Avoidance may act 6 s ahead of the closest and the flight drift 5 s from the plan, so the
  // plan foresees what is flown between 9 and 27 s: a conflict flown from 10 to 12 s, one from 27 to 30 s
  // (starting on the bound); not one from 40 to 41 s, nor one of a and c at the planned time.
  Mission m = drones_a_and_b();
  m.drones.emplace_back();
  m.drones.back().id = "c";
  const auto flown = [](const char* other, double start, double end) {
    return nlohmann::json{{"drones", {"a", other}}, {"start", start}, {"end", end}, {"avoided", true}};
  };
  const nlohmann::json log = {
      {"conflicts",
       nlohmann::json::array({flown("b", 10, 12), flown("b", 27, 30), flown("b", 40, 41), flown("c", 20, 21)})},
      {"planned_conflicts",
       nlohmann::json::array({nlohmann::json{{"drones", {"b", "a"}}, {"start", 20.0}, {"end", 22.0}, {"at", 21.0}}})}};
  // Act
  const auto conflicts = conflict_report(m, log, Truth{}, 1.0);
  // Assert
  ASSERT_EQ(conflicts.size(), 4u);
  EXPECT_TRUE(conflicts[0]["predicted"].get<bool>());
  EXPECT_DOUBLE_EQ(conflicts[0]["planned_at"].get<double>(), 21.0);
  EXPECT_TRUE(conflicts[1]["predicted"].get<bool>());
  EXPECT_FALSE(conflicts[2]["predicted"].get<bool>());
  EXPECT_FALSE(conflicts[2].contains("planned_at"));
  EXPECT_FALSE(conflicts[3]["predicted"].get<bool>());
}

TEST(ClosestPair, ReadsTheOtherDroneBetweenItsRowsWhenEachHasASimulatorOfItsOwn) {
  // Arrange: a hovers at (0, 0, 10), a row every 20 ms from t=0; b flies x = 5 - 10 t at y = 1, its rows
  // 10 ms out of phase (t = 0.01, 0.03, ...), as from two simulators. By hand: closest 1 m at t=0.5.
  std::vector<DroneSample> a, b;
  for (int k = 0; k <= 50; ++k) {
    DroneSample s;
    s.t = 0.02 * k;
    s.p = Vec3(0, 0, 10);
    a.push_back(s);
    s.t = 0.01 + 0.02 * k;
    s.p = Vec3(5 - 10 * s.t, 1, 10);
    b.push_back(s);
  }
  // Act
  const Closest c = closest_pair(a, 0.0, b, 0.0, 0.0, 1.0);
  const Closest never_together = closest_pair(a, 0.0, b, 0.0, 1.5, 2.0);
  // Assert
  EXPECT_NEAR(c.distance, 1.0, 1e-9);
  EXPECT_NEAR(c.time, 0.5, 1e-9);
  EXPECT_EQ(never_together.time, -1.0);
}

TEST(ClosestPair, AGapInTheOtherDronesRecordIsNotReadAsAPosition) {
  // Arrange: b's rows at t=0 (x=0) and t=1 (x=0, far side of a gap); a passes right between them at t=0.5.
  std::vector<DroneSample> a(1), b(2);
  a[0].t = 0.5;
  a[0].p = Vec3(0, 0, 10);
  b[0].t = 0.0;
  b[0].p = Vec3(0, 50, 10);
  b[1].t = 1.0;
  b[1].p = Vec3(0, -50, 10);
  // Act: interpolated across the gap, b would be at a's position.
  const Closest c = closest_pair(a, 0.0, b, 0.0, 0.0, 1.0);
  // Assert
  EXPECT_EQ(c.time, -1.0);
}

}  // namespace
}  // namespace cf::report
