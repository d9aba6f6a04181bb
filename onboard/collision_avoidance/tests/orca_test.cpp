#include "cf/collision_avoidance/orca.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace cf::avoidance {
namespace {

OrcaSettings settings() {
  OrcaSettings s;
  s.time_horizon = 6.0;
  s.time_step = 0.2;
  s.tie_break_speed = 0.5;
  return s;
}

TEST(RightOf, IsTheHorizontalRightHandSide) {
  EXPECT_TRUE(right_of(Vec3(10, 0, 0)).isApprox(Vec3(0, -1, 0)));
  EXPECT_TRUE(right_of(Vec3(0, 5, 3)).isApprox(Vec3(1, 0, 0)));
  // Vertical: the pair still gets opposite sides.
  EXPECT_TRUE(right_of(Vec3(0, 0, 4)).isApprox(-right_of(Vec3(0, 0, -4))));
}

TEST(OrcaPlane, HeadOnBothTurnRightAndTheNewRelativeVelocityGrazesTheCone) {
  // Arrange: 20 m apart, closing at 4 m/s, radius 5: the cone's half-angle is asin(5/20) = 14.48 deg.
  const OrcaSettings s = settings();
  const OrcaNeighbour east{Vec3(20, 0, 0), Vec3(-2, 0, 0), 5.0, 0.5};
  const OrcaNeighbour west{Vec3(-20, 0, 0), Vec3(2, 0, 0), 5.0, 0.5};

  // Act
  const OrcaPlane mine = orca_plane(east, Vec3(2, 0, 0), s);
  const OrcaPlane theirs = orca_plane(west, Vec3(-2, 0, 0), s);
  const Vec3 v_mine = solve_velocity({mine}, Vec3(2, 0, 0), 6.0);
  const Vec3 v_theirs = solve_velocity({theirs}, Vec3(-2, 0, 0), 6.0);

  // Assert: normal (-sin, -cos, 0) of the right leg; each takes half: u = 1 * normal, half of it each.
  EXPECT_NEAR(mine.normal.x(), -0.25, 1e-9);
  EXPECT_NEAR(mine.normal.y(), -std::sqrt(1 - 0.0625), 1e-9);
  EXPECT_NEAR(v_mine.x(), 2 - 0.125, 1e-9);
  EXPECT_NEAR(v_mine.y(), -0.5 * std::sqrt(1 - 0.0625), 1e-9);  // east-bound goes south: its right
  EXPECT_TRUE(v_theirs.isApprox(-v_mine, 1e-9));                // west-bound goes north: its right
  const Vec3 relative = v_mine - v_theirs;
  EXPECT_NEAR(std::atan2(-relative.y(), relative.x()), std::asin(0.25), 1e-9);
}

TEST(OrcaPlane, ASmallMissToTheLeftStillPassesOnTheRight) {
  // The relative velocity misses 0.2 m/s to the left; the tie-break speed (0.5) keeps both on the right.
  const OrcaSettings s = settings();
  const OrcaPlane mine = orca_plane({Vec3(20, 0, 0), Vec3(-2, 0.1, 0), 5.0, 0.5}, Vec3(2, -0.1, 0), s);
  EXPECT_LT(mine.normal.y(), 0.0);
  const OrcaPlane theirs = orca_plane({Vec3(-20, 0, 0), Vec3(2, -0.1, 0), 5.0, 0.5}, Vec3(-2, 0.1, 0), s);
  EXPECT_TRUE(theirs.normal.isApprox(-mine.normal, 1e-12));
}

TEST(OrcaPlane, AConflictBeyondTheHorizonDoesNotChangeTheVelocity) {
  // 100 m apart closing at 4 m/s: contact after 23.75 s, beyond the 6 s horizon.
  const OrcaPlane p = orca_plane({Vec3(100, 0, 0), Vec3(-2, 0, 0), 5.0, 0.5}, Vec3(2, 0, 0), settings());
  EXPECT_TRUE(solve_velocity({p}, Vec3(2, 0, 0), 6.0).isApprox(Vec3(2, 0, 0)));
}

TEST(OrcaPlane, AnOverlapIsResolvedWithinOneTimeStep) {
  // 2 m apart, radius 5, both still: the relative velocity must reach (5 - 2) / 0.2 = 15 m/s apart,
  // half each; the speed limit caps it.
  const OrcaPlane p = orca_plane({Vec3(2, 0, 0), Vec3::Zero(), 5.0, 0.5}, Vec3::Zero(), settings());
  EXPECT_TRUE(p.normal.isApprox(Vec3(-1, 0, 0)));
  EXPECT_NEAR(p.point.x(), -7.5, 1e-9);
  EXPECT_TRUE(solve_velocity({p}, Vec3::Zero(), 6.0).isApprox(Vec3(-6, 0, 0)));
}

TEST(OrcaPlane, ANeighbourThatDoesNotAvoidLeavesAllOfItToUs) {
  const OrcaSettings s = settings();
  const OrcaPlane half = orca_plane({Vec3(20, 0, 0), Vec3(-2, 0, 0), 5.0, 0.5}, Vec3(2, 0, 0), s);
  const OrcaPlane full = orca_plane({Vec3(20, 0, 0), Vec3(-2, 0, 0), 5.0, 1.0}, Vec3(2, 0, 0), s);
  EXPECT_TRUE((full.point - Vec3(2, 0, 0)).isApprox(2.0 * (half.point - Vec3(2, 0, 0))));
}

TEST(SolveVelocity, MatchesABruteForceSearchOnRandomCrowds) {
  // Arrange: random crowds of six; the brute force samples the speed ball for the allowed velocity
  // closest to the preferred one.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-30, 30), vel(-4, 4), unit(-1, 1);
  const OrcaSettings s = settings();
  const auto allowed = [](const std::vector<OrcaPlane>& planes, const Vec3& v) {
    for (const auto& pl : planes)
      if (pl.normal.dot(v - pl.point) < -1e-6) return false;
    return true;
  };
  int feasible = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 own_v(vel(rng), vel(rng), 0.3 * vel(rng));
    std::vector<OrcaPlane> planes;
    for (int i = 0; i < 6; ++i) {
      Vec3 p(pos(rng), pos(rng), 0.2 * pos(rng));
      if (p.norm() < 6.0) p = p.normalized() * 6.0;
      planes.push_back(orca_plane({p, Vec3(vel(rng), vel(rng), 0), 5.0, 0.5}, own_v, s));
    }
    // Act
    const Vec3 v = solve_velocity(planes, own_v, 6.0);
    // Assert
    ASSERT_LE(v.norm(), 6.0 + 1e-9);
    double best = 1e9;
    for (int k = 0; k < 20000; ++k) {
      const Vec3 sample = 6.0 * Vec3(unit(rng), unit(rng), unit(rng)) / std::sqrt(3.0);
      if (allowed(planes, sample)) best = std::min(best, (sample - own_v).norm());
    }
    if (allowed(planes, v)) {
      ++feasible;
      EXPECT_LE((v - own_v).norm(), best + 1e-6) << "trial " << trial << ": a sample is closer";
    } else {
      EXPECT_EQ(best, 1e9) << "trial " << trial << ": infeasible answer, yet a sample keeps every plane";
    }
  }
  EXPECT_GT(feasible, 40);
}

TEST(SolveVelocity, BoxedInTakesTheLeastViolation) {
  // Two planes that exclude each other (v.x >= 1 and v.x <= -1): the middle, x = 0.
  const std::vector<OrcaPlane> planes{{Vec3(1, 0, 0), Vec3(1, 0, 0)}, {Vec3(-1, 0, 0), Vec3(-1, 0, 0)}};
  const Vec3 v = solve_velocity(planes, Vec3(3, 0, 0), 6.0);
  EXPECT_NEAR(v.x(), 0.0, 1e-9);
}

TEST(SolveVelocity, ThePreferredVelocityWinsWhenNothingIsInTheWay) {
  EXPECT_TRUE(solve_velocity({}, Vec3(1, 2, 0.5), 6.0).isApprox(Vec3(1, 2, 0.5)));
  EXPECT_NEAR(solve_velocity({}, Vec3(8, 6, 0), 5.0).norm(), 5.0, 1e-12);
}

}  // namespace
}  // namespace cf::avoidance
