// Shots on paths that turn: the rounded rail, the trailer on a circle's arc, and every formation offset
// swept round 45 and 90 degree bends at 2 to 8 m/s.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cf/common/shots/rail.hpp"
#include "cf/common/shots/shot_geometry.hpp"
#include "cf/common/shots/trailer_reference.hpp"

namespace cf {
namespace {

struct Sampled {
  std::vector<double> s;
  std::vector<double> heading;  // unwrapped
  std::vector<Vec3> point;
};

Sampled sample(const Rail& rail, double ds) {
  Sampled out;
  double prev = rail.heading_at(0.0);
  for (double s = 0.0; s <= rail.length(); s += ds) {
    const double h = prev + wrap_angle(rail.heading_at(s) - prev);
    out.s.push_back(s);
    out.heading.push_back(h);
    out.point.push_back(rail.point_at(s));
    prev = h;
  }
  return out;
}

TEST(RoundedRail, ARightAngleCornerTurnsNoTighterThanItsRadiusOverPiRMetres) {
  // Arrange: east 50 m, then north 50 m; corner radius 10 m.
  constexpr double kR = 10.0;
  const Rail rail = Rail::rounded({{0, 0, 0}, {50, 0, 0}, {50, 50, 0}}, kR);
  // Act
  const Sampled r = sample(rail, 0.05);
  // Assert: the heading only ever turns left, from east to north.
  double entry = -1.0, tightest = 0.0, nearest = 1e9;
  Vec3 nearest_point = Vec3::Zero();
  for (std::size_t i = 0; i < r.s.size(); ++i) {
    if (i > 0) {
      EXPECT_GE(r.heading[i], r.heading[i - 1] - 1e-12) << "at s=" << r.s[i];
    }
    if (entry < 0 && r.point[i].y() > 1e-9) entry = r.point[i].x();  // where the curve leaves the first leg
    if (i >= 20) tightest = std::max(tightest, (r.heading[i] - r.heading[i - 20]) / (r.s[i] - r.s[i - 20]));
    const double d = (r.point[i] - Vec3(50, 0, 0)).norm();
    if (d < nearest) {
      nearest = d;
      nearest_point = r.point[i];
    }
  }
  EXPECT_NEAR(r.heading.back(), kPi / 2, 1e-9);
  // Peak curvature 1 / R, mean half of it.
  EXPECT_LE(tightest, 1.0 / kR * 1.01);
  EXPECT_GE(tightest, 1.0 / kR * 0.97);
  // It passes the corner on its bisector, between where a circle of radius R and one of 2R would.
  EXPECT_NEAR(50.0 - nearest_point.x(), nearest_point.y(), 0.1);
  EXPECT_GT(nearest, kR * (std::sqrt(2.0) - 1.0));
  EXPECT_LT(nearest, 2.0 * kR * (std::sqrt(2.0) - 1.0));
  // The corner replaces its two legs (50 - entry each, by symmetry) by pi R metres of curve.
  EXPECT_NEAR(rail.length(), 100.0 - 2.0 * (50.0 - entry) + kPi * kR, 0.1);
}

TEST(RoundedRail, CornersSharingAShortSegmentTurnTighterAndStillMeetOnIt) {
  // Arrange: a 10 m jog between two 90 degree corners that ask for 20 m radii.
  const Rail rail = Rail::rounded({{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {20, 10, 0}}, 20.0);
  // Act
  const Sampled r = sample(rail, 0.05);
  // Assert: the S is symmetric about the jog's middle, and ends heading east again.
  EXPECT_NEAR((rail.point_at(rail.length() / 2) - Vec3(10, 5, 0)).norm(), 0.0, 0.01)
      << rail.point_at(rail.length() / 2).transpose();
  EXPECT_NEAR(r.heading.back(), 0.0, 1e-9);
  double highest = 0.0;
  for (const double h : r.heading) highest = std::max(highest, h);
  EXPECT_NEAR(highest, kPi / 2, deg2rad(1.0));
}

TEST(RoundedRail, AStraightRailAndARadiusOfZeroKeepTheWaypoints) {
  const std::vector<Vec3> bent{{0, 0, 0}, {30, 0, 0}, {30, 40, 0}};
  EXPECT_EQ(Rail::rounded(bent, 0.0).points().size(), 3u);
  EXPECT_NEAR(Rail::rounded({{0, 0, 0}, {10, 0, 0}, {20, 0, 0}}, 10.0).length(), 20.0, 1e-9);
}

TEST(CurvedRt, OnACircleTheBarLagsByAsinLOverRAndTheFrameTurnsAtVOverR) {
  // Arrange: RT round a circle of radius 20 m at 4 m/s, bar 10 m; a lateral 10 m inside and outside.
  constexpr double kR = 20.0, kV = 4.0, kL = 10.0, kDt = 0.01;
  TrailerReference trailer(kL);
  trailer.reset({Vec3(kR, 0, 0), Vec3(0, kV, 0), kPi / 2});
  ShotSpec inside;
  inside.type = ShotType::Lateral;
  inside.duration = 1000;
  inside.params.y_0 = 10.0;  // left of the RT: toward the centre
  ShotSpec outside = inside;
  outside.params.y_0 = -10.0;
  RtFrame f;
  double angle = 0.0;
  // Act: three laps.
  for (int i = 0; i < static_cast<int>(3 * 2 * kPi * kR / kV / kDt); ++i) {
    angle += kV / kR * kDt;
    const Vec3 p(kR * std::cos(angle), kR * std::sin(angle), 0);
    const Vec3 v(-kV * std::sin(angle), kV * std::cos(angle), 0);
    f = trailer.update(p, v, kDt);
  }
  // Assert, by hand: sin(lag) = L / R = 1/2, lag 30 deg behind the tangent; the frame turns at v / R.
  const double tangent = angle + kPi / 2;
  EXPECT_NEAR(wrap_angle(tangent - f.heading), deg2rad(30.0), deg2rad(0.2));
  EXPECT_NEAR(f.heading_rate, kV / kR, 1e-3);
  // A point at (0, y) in the frame moves at (v cos 30 - w y, v sin 30): 10 m inside
  // (3.464 - 2, 2) = 2.48 m/s, forward; 10 m outside (3.464 + 2, 2) = 5.82 m/s.
  const auto in = ShotGeometry(inside).reference(f, f, 10.0, std::nullopt);
  const auto out = ShotGeometry(outside).reference(f, f, 10.0, std::nullopt);
  EXPECT_NEAR(in.velocity.norm(), 2.48, 0.01);
  EXPECT_NEAR(out.velocity.norm(), 5.82, 0.01);
  const Vec2 forward(std::cos(f.heading), std::sin(f.heading));
  EXPECT_GT(in.velocity.head<2>().dot(forward), 1.4);
}

struct Bend {
  double turn_deg;
  double speed;
};

class CurvedRtBends : public ::testing::TestWithParam<Bend> {};

ShotSpec formation(ShotType type, double x_s, double x_e, double y_0, const Bend& bend) {
  ShotSpec s;
  s.type = type;
  s.st_type = StType::Virtual;
  s.rt_speed = bend.speed;
  // 60 m in, the bend at the origin, 60 m out.
  const double t = deg2rad(bend.turn_deg);
  s.rt_path = {{-60, 0, 0}, {0, 0, 0}, {60 * std::cos(t), 60 * std::sin(t), 0}};
  s.duration = 120.0 / bend.speed;
  s.params.x_s = x_s;
  s.params.x_e = x_e;
  s.params.y_0 = y_0;
  s.params.z_0 = 4.0;
  return s;
}

// The reference a drone flies (the executor's trailer on the shot's rail), sampled every dt while the RT
// moves (it stops at the rail's end).
std::vector<ShotReference> flown_reference(const ShotSpec& shot, double dt) {
  TowedTrajectory towed(VirtualTrajectory(shot), trailer_length(shot), 0.0);
  const ShotGeometry g(shot);
  const RtFrame start = VirtualTrajectory(shot).frame_at(0.0);
  std::vector<ShotReference> out;
  for (double tau = 0.0; tau <= shot.duration; tau += dt) {
    const RtFrame f = towed.at(tau);
    if (f.s_rate <= 0.0) break;
    out.push_back(g.reference(f, start, tau, f.origin));
  }
  return out;
}

double max_jerk(const std::vector<ShotReference>& r, double dt) {
  double worst = 0.0;
  for (std::size_t i = 2; i + 1 < r.size(); ++i) {
    // The third difference of position over dt^3 (the velocity's second difference over dt^2).
    const Vec3 j = (r[i + 1].velocity - 2.0 * r[i].velocity + r[i - 1].velocity) / (dt * dt);
    worst = std::max(worst, j.norm());
  }
  return worst;
}

TEST_P(CurvedRtBends, EveryFormationSweepsRoundWithoutALoopWithinTwiceTheRtSpeedAndBoundedJerk) {
  const Bend bend = GetParam();
  struct Case {
    const char* name;
    ShotSpec shot;
  };
  const std::vector<Case> cases{
      {"lateral inside", formation(ShotType::Lateral, 0, 0, 10, bend)},
      {"lateral outside", formation(ShotType::Lateral, 0, 0, -10, bend)},
      {"flyby inside", formation(ShotType::Flyby, -10, 10, 9, bend)},
      {"lead", formation(ShotType::Lead, 10, 15, 0, bend)},
      {"chase", formation(ShotType::Chase, -15, -8, 0, bend)},
  };
  for (const auto& c : cases) {
    // Arrange
    const double ramp = std::abs(c.shot.params.x_e - c.shot.params.x_s) / c.shot.duration;
    // Act
    const auto fine = flown_reference(c.shot, 0.01);
    const auto finer = flown_reference(c.shot, 0.005);
    // Assert: the direction of travel turns one way only, by the bend, never back (beyond rounding:
    // the rail's points are 2 theta R / 200 m apart).
    double prev = 0.0, turned = 0.0, furthest = 0.0, slowest = 1e9, fastest = 0.0;
    for (std::size_t i = 1; i < fine.size(); ++i) {
      const Vec2 v = fine[i].velocity.head<2>();
      const double h = std::atan2(v.y(), v.x());
      slowest = std::min(slowest, v.norm());
      fastest = std::max(fastest, v.norm());
      if (i > 1) turned += wrap_angle(h - prev);
      furthest = std::max(furthest, turned);
      EXPECT_GT(turned, furthest - deg2rad(0.05)) << c.name << " turns back at tau " << static_cast<double>(i) * 0.01;
      prev = h;
    }
    EXPECT_NEAR(rad2deg(turned), bend.turn_deg, 0.5) << c.name;
    EXPECT_GT(slowest, 0.3 * bend.speed) << c.name;
    EXPECT_LT(fastest, 2.0 * bend.speed + ramp) << c.name;
    // Bounded jerk: it does not grow as the step shrinks (a corner in the velocity would double it).
    const double j = max_jerk(fine, 0.01);
    EXPECT_LT(max_jerk(finer, 0.005), 1.2 * j + 1e-3) << c.name;
    // By hand: on the corner the RT's own jerk peaks at v^3 pi / (2 theta R^2), 0.018 v^3 (s^-3 m^-2)
    // on the tightest corner here (45 deg, R = 7.5 m); an offset point's stays within 0.02 v^3.
    EXPECT_LT(j, 0.02 * std::pow(bend.speed, 3)) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Bends, CurvedRtBends,
                         ::testing::Values(Bend{45, 2}, Bend{45, 4}, Bend{45, 8}, Bend{90, 2}, Bend{90, 4},
                                           Bend{90, 8}),
                         [](const auto& bend) {
                           return std::to_string(static_cast<int>(bend.param.turn_deg)) + "deg_at_" +
                                  std::to_string(static_cast<int>(bend.param.speed)) + "mps";
                         });

}  // namespace
}  // namespace cf
