#include "cf/collision_avoidance/collision_avoider.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <random>

namespace cf::avoidance {
namespace {

VehicleState flying(const std::string& id, const Vec3& p, const Vec3& v, double stamp) {
  VehicleState s;
  s.drone_id = id;
  s.position = p;
  s.velocity = v;
  s.stamp = stamp;
  s.flight_state = FlightState::FlyingAuto;
  return s;
}

TEST(ClosestApproach, HandNumbers) {
  // From (10, 0) at (-2, 1): closest at t = 20 / 5 = 4 s, at (2, 4): sqrt(20) m.
  const auto ca = closest_approach(Vec3(10, 0, 0), Vec3(-2, 1, 0), 10.0);
  EXPECT_NEAR(ca.time, 4.0, 1e-12);
  EXPECT_NEAR(ca.distance, std::sqrt(20.0), 1e-12);
  // A 3 s horizon stops it at (4, 3): 5 m.
  EXPECT_NEAR(closest_approach(Vec3(10, 0, 0), Vec3(-2, 1, 0), 3.0).distance, 5.0, 1e-12);
  // Moving apart: now is the closest.
  EXPECT_NEAR(closest_approach(Vec3(10, 0, 0), Vec3(2, 0, 0), 10.0).time, 0.0, 1e-12);
}

TEST(CollisionAvoider, WarnsOfAHeadOnConflictAndNamesTheOtherDrone) {
  CollisionAvoider a(AvoidanceSettings{});
  a.on_neighbour("bravo", {Vec3(20, 0, 10), Vec3(-2, 0, 0), 0.0, FlightState::FlyingAuto});
  const auto d =
      a.step(flying("alpha", Vec3(0, 0, 10), Vec3(2, 0, 0), 0.0), Vec3(2, 0, 0), AvoidanceRole::Transit, 0.0);
  ASSERT_TRUE(d.active);
  EXPECT_EQ(d.other, "bravo");
  EXPECT_NEAR(d.time_to_closest, 5.0, 1e-9);
  EXPECT_NEAR(d.closest_distance, 0.0, 1e-9);
  EXPECT_NEAR(d.distance, 20.0, 1e-9);
  EXPECT_LT(d.velocity.y(), -0.1);  // to its right
}

TEST(CollisionAvoider, BringsALateStateToNowWithItsVelocity) {
  // Bravo's state is 0.5 s old: it is now at (11, 5), not (12, 5).
  CollisionAvoider a(AvoidanceSettings{});
  a.on_neighbour("bravo", {Vec3(12, 5, 10), Vec3(-2, 0, 0), 1.5, FlightState::FlyingAuto});
  const auto d = a.step(flying("alpha", Vec3(0, 0, 10), Vec3::Zero(), 2.0), Vec3(0, 0, 0), AvoidanceRole::Transit, 2.0);
  // Closest approach to a still drone: bravo passes at 5 m, inside the radius 3 + 2 + 2 * 0.5 = 6.
  ASSERT_TRUE(d.active);
  EXPECT_NEAR(d.distance, std::hypot(11.0, 5.0), 1e-9);
  EXPECT_NEAR(d.time_to_closest, 5.5, 1e-9);
  EXPECT_NEAR(d.closest_distance, 5.0, 1e-9);
}

TEST(CollisionAvoider, ForgetsSilentDronesAndIgnoresLandedOnesAndOlderSamples) {
  CollisionAvoider a(AvoidanceSettings{});
  a.on_neighbour("silent", {Vec3(5, 0, 10), Vec3::Zero(), 0.0, FlightState::FlyingAuto});
  a.on_neighbour("landed", {Vec3(4, 0, 10), Vec3::Zero(), 1.9, FlightState::LandedArmed});
  a.on_neighbour("late", {Vec3(60, 0, 10), Vec3::Zero(), 1.9, FlightState::FlyingAuto});
  a.on_neighbour("late", {Vec3(4, 0, 10), Vec3::Zero(), 1.5, FlightState::FlyingAuto});  // older: ignored
  const auto d = a.step(flying("alpha", Vec3(0, 0, 10), Vec3::Zero(), 2.0), Vec3::Zero(), AvoidanceRole::Transit, 2.0);
  EXPECT_FALSE(d.active);
  EXPECT_EQ(d.neighbours, 1u);  // only "late", at 60 m
  EXPECT_EQ(a.known(), 2u);     // "silent" (2 s old) forgotten
  EXPECT_EQ(a.reordered(), 1u);
}

TEST(CollisionAvoider, StaysActiveForTheHoldTimeThenClears) {
  AvoidanceSettings s;
  s.hold_time = 1.0;
  CollisionAvoider a(s);
  a.on_neighbour("bravo", {Vec3(20, 0, 10), Vec3(-2, 0, 0), 0.0, FlightState::FlyingAuto});
  ASSERT_TRUE(
      a.step(flying("alpha", Vec3(0, 0, 10), Vec3(2, 0, 0), 0.0), Vec3(2, 0, 0), AvoidanceRole::Transit, 0.0).active);
  // Bravo is now far behind and going away.
  a.on_neighbour("bravo", {Vec3(-60, 0, 10), Vec3(-2, 0, 0), 0.5, FlightState::FlyingAuto});
  const auto held =
      a.step(flying("alpha", Vec3(0, 0, 10), Vec3(2, 0, 0), 0.5), Vec3(2, 0, 0), AvoidanceRole::Transit, 0.5);
  EXPECT_TRUE(held.active);
  EXPECT_EQ(held.other, "bravo");
  EXPECT_TRUE(held.velocity.isApprox(Vec3(2, 0, 0)));
  a.on_neighbour("bravo", {Vec3(-62, 0, 10), Vec3(-2, 0, 0), 1.6, FlightState::FlyingAuto});
  EXPECT_FALSE(
      a.step(flying("alpha", Vec3(0, 0, 10), Vec3(2, 0, 0), 1.6), Vec3(2, 0, 0), AvoidanceRole::Transit, 1.6).active);
}

// A closed loop on one thread: drones with the simulator's velocity response (first order, 0.3 s,
// 4 m/s^2), each flying at 5 m/s to its goal, telemetry every `telemetry_every` 10 ms steps (10 Hz by
// default) with loss and delay, avoidance at 20 Hz.
struct Flight {
  double min_separation = 1e9;
  double last_arrival = 0.0;
  bool all_arrived = false;
  std::vector<double> max_off_line;  // per drone: furthest from its straight line start-goal, m
  std::vector<int> avoiding_steps;   // per drone: avoidance steps with a warning active
};

double off_line(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = (b - a).normalized();
  return (p - a - (p - a).dot(d) * d).norm();
}

// roles: what each drone is doing (default: all in transit).
Flight fly(const std::vector<Vec3>& starts, const std::vector<Vec3>& goals, bool avoid, double loss, double delay,
           int telemetry_every = 10, std::vector<AvoidanceRole> roles = {}) {
  const std::size_t n = starts.size();
  if (roles.empty()) roles.assign(n, AvoidanceRole::Transit);
  std::vector<Vec3> p = starts, v(n, Vec3::Zero()), cmd(n, Vec3::Zero());
  std::vector<CollisionAvoider> avoiders(n, CollisionAvoider(AvoidanceSettings{}));
  struct Packet {
    double deliver;
    std::size_t from;
    NeighbourState state;
  };
  std::deque<Packet> link;
  std::mt19937 rng(42);
  std::bernoulli_distribution lost(loss);
  Flight f;
  f.max_off_line.assign(n, 0.0);
  f.avoiding_steps.assign(n, 0);
  const double dt = 0.01;
  std::vector<double> arrived(n, -1.0);
  for (int k = 0; k < 6000; ++k) {
    const double t = k * dt;
    if (k % telemetry_every == 0) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!lost(rng)) link.push_back({t + delay, i, {p[i], v[i], t, FlightState::FlyingAuto, roles[i]}});
      }
    }
    while (!link.empty() && link.front().deliver <= t + 1e-9) {
      for (std::size_t j = 0; j < n; ++j) {
        if (j != link.front().from) avoiders[j].on_neighbour(std::to_string(link.front().from), link.front().state);
      }
      link.pop_front();
    }
    if (k % 5 == 0) {
      for (std::size_t i = 0; i < n; ++i) {
        Vec3 wanted = goals[i] - p[i];
        wanted = wanted.norm() > 1e-9 ? Vec3(wanted.normalized() * std::min(5.0, wanted.norm())) : Vec3::Zero();
        const auto d = avoiders[i].step(flying(std::to_string(i), p[i], v[i], t), wanted, roles[i], t);
        cmd[i] = avoid && d.active ? d.velocity : wanted;
        if (d.active) ++f.avoiding_steps[i];
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 a = (cmd[i] - v[i]) / 0.3;
      if (a.norm() > 4.0) a *= 4.0 / a.norm();
      v[i] += a * dt;
      p[i] += v[i] * dt;
      if (arrived[i] < 0 && (p[i] - goals[i]).norm() < 1.0) arrived[i] = t;
      f.max_off_line[i] = std::max(f.max_off_line[i], off_line(p[i], starts[i], goals[i]));
      for (std::size_t j = 0; j < i; ++j) f.min_separation = std::min(f.min_separation, (p[i] - p[j]).norm());
    }
  }
  f.all_arrived = std::all_of(arrived.begin(), arrived.end(), [](double a) { return a >= 0; });
  for (double a : arrived) f.last_arrival = std::max(f.last_arrival, a);
  return f;
}

std::vector<Vec3> circle(std::size_t n, double radius, double phase) {
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = phase + 2 * kPi * static_cast<double>(i) / static_cast<double>(n);
    out.emplace_back(radius * std::cos(a), radius * std::sin(a), 10.0);
  }
  return out;
}

TEST(CollisionAvoiderLoop, HeadOnKeepsTheMinimumOnALossyLateLink) {
  const std::vector<Vec3> starts{{-30, 0, 10}, {30, 0, 10}}, goals{{30, 0, 10}, {-30, 0, 10}};
  const Flight with = fly(starts, goals, true, 0.05, 0.1);
  const Flight without = fly(starts, goals, false, 0.05, 0.1);
  std::printf("head-on: min separation %.2f m with avoidance, %.2f m without; arrived by %.1f s\n", with.min_separation,
              without.min_separation, with.last_arrival);
  EXPECT_GE(with.min_separation, 3.0);
  EXPECT_TRUE(with.all_arrived);
  EXPECT_LT(without.min_separation, 1.0);
}

TEST(CollisionAvoiderLoop, EightDronesCrossingTheCentreKeepTheMinimumAndAllArrive) {
  const auto starts = circle(8, 30, 0.0), goals = circle(8, 30, kPi);
  const Flight with = fly(starts, goals, true, 0.05, 0.1);
  std::printf("eight: min separation %.2f m, all arrived by %.1f s\n", with.min_separation, with.last_arrival);
  EXPECT_GE(with.min_separation, 3.0);
  EXPECT_TRUE(with.all_arrived) << "deadlock: not every drone reached its goal in 60 s";
  EXPECT_LT(fly(starts, goals, false, 0.05, 0.1).min_separation, 1.0);
}

TEST(CollisionAvoiderLoop, TwentyDronesCrossingTheCentreKeepTheMinimumAndAllArrive) {
  const auto starts = circle(20, 40, 0.0), goals = circle(20, 40, kPi);
  const Flight with = fly(starts, goals, true, 0.05, 0.1);
  std::printf("twenty: min separation %.2f m, all arrived by %.1f s\n", with.min_separation, with.last_arrival);
  EXPECT_GE(with.min_separation, 3.0);
  EXPECT_TRUE(with.all_arrived) << "deadlock: not every drone reached its goal in 60 s";
}

TEST(CollisionAvoiderLoop, TelemetryAt5HzIsEnough) {
  const Flight head_on = fly({{-30, 0, 10}, {30, 0, 10}}, {{30, 0, 10}, {-30, 0, 10}}, true, 0.05, 0.1, 20);
  const Flight eight = fly(circle(8, 30, 0.0), circle(8, 30, kPi), true, 0.05, 0.1, 20);
  std::printf("5 Hz: head-on %.2f m, eight %.2f m\n", head_on.min_separation, eight.min_separation);
  EXPECT_GE(head_on.min_separation, 3.0);
  EXPECT_GE(eight.min_separation, 3.0);
  EXPECT_TRUE(eight.all_arrived);
}

TEST(CollisionAvoiderLoop, FourCornersSwapKeepTheMinimum) {
  const auto starts = circle(4, 25, kPi / 4), goals = circle(4, 25, kPi / 4 + kPi);
  const Flight with = fly(starts, goals, true, 0.05, 0.1);
  EXPECT_GE(with.min_separation, 3.0);
  EXPECT_TRUE(with.all_arrived);
}

TEST(AvoidanceShare, AShootingDroneHasTheWayOverOneThatIsNotAndDronesOfOneRankShare) {
  // Arrange: a neighbour flying normally, its state fresh, 10 m away.
  const AvoidanceSettings s;
  auto other = [](AvoidanceRole role, FlightState state = FlightState::FlyingAuto) {
    NeighbourState n;
    n.role = role;
    n.flight_state = state;
    return n;
  };
  using R = AvoidanceRole;
  // Act and assert: this drone's share of the avoidance.
  EXPECT_DOUBLE_EQ(avoidance_share(R::Shooting, other(R::Waiting), 0.1, 10.0, s), 0.0);
  EXPECT_DOUBLE_EQ(avoidance_share(R::Shooting, other(R::Transit), 0.1, 10.0, s), 0.0);
  EXPECT_DOUBLE_EQ(avoidance_share(R::Shooting, other(R::Idle), 0.1, 10.0, s), 0.0);
  EXPECT_DOUBLE_EQ(avoidance_share(R::Waiting, other(R::Shooting), 0.1, 10.0, s), 1.0);
  EXPECT_DOUBLE_EQ(avoidance_share(R::Idle, other(R::Shooting), 0.1, 10.0, s), 1.0);
  EXPECT_DOUBLE_EQ(avoidance_share(R::Shooting, other(R::Shooting), 0.1, 10.0, s), 0.5);
  EXPECT_DOUBLE_EQ(avoidance_share(R::Transit, other(R::Waiting), 0.1, 10.0, s), 0.5);
  // The way is given, never assumed: a late state, or drones already too close, and the shooter avoids too.
  EXPECT_DOUBLE_EQ(avoidance_share(R::Shooting, other(R::Waiting), 0.6, 10.0, s), 0.5);
  EXPECT_DOUBLE_EQ(avoidance_share(R::Shooting, other(R::Transit), 0.1, 2.5, s), 0.5);
  // A neighbour landing (or in trouble) does not avoid, whatever this one does.
  EXPECT_DOUBLE_EQ(avoidance_share(R::Shooting, other(R::Idle, FlightState::Landing), 0.1, 10.0, s), 1.0);
}

TEST(CollisionAvoiderLoop, HeadOnAShootingDroneKeepsItsLineAndTheOneInTransitGivesWay) {
  // Arrange: head-on at 5 m/s each, 60 m apart, on the lossy late link.
  const std::vector<Vec3> starts{{-30, 0, 10}, {30, 0, 10}}, goals{{30, 0, 10}, {-30, 0, 10}};
  // Act
  const Flight shared = fly(starts, goals, true, 0.05, 0.1);
  const Flight priority = fly(starts, goals, true, 0.05, 0.1, 10, {AvoidanceRole::Shooting, AvoidanceRole::Transit});
  std::printf("head-on, shooting vs transit: off its line %.2f m (shooter), %.2f m (other); shared: %.2f / %.2f m\n",
              priority.max_off_line[0], priority.max_off_line[1], shared.max_off_line[0], shared.max_off_line[1]);
  // Assert: sharing, both swerve; with the right of way, the shooter flies its line untouched (no warning
  // of its own: its shot loses nothing) and the other swerves by the whole separation.
  EXPECT_GT(shared.max_off_line[0], 1.0);
  EXPECT_GT(shared.max_off_line[1], 1.0);
  EXPECT_EQ(priority.avoiding_steps[0], 0);
  EXPECT_LT(priority.max_off_line[0], 1e-9);
  EXPECT_GT(priority.max_off_line[1], 3.0);
  EXPECT_GE(priority.min_separation, 3.0);
  EXPECT_TRUE(priority.all_arrived);
}

}  // namespace
}  // namespace cf::avoidance
