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
  const auto d = a.step(flying("alpha", Vec3(0, 0, 10), Vec3(2, 0, 0), 0.0), Vec3(2, 0, 0), 0.0);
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
  const auto d = a.step(flying("alpha", Vec3(0, 0, 10), Vec3::Zero(), 2.0), Vec3(0, 0, 0), 2.0);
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
  const auto d = a.step(flying("alpha", Vec3(0, 0, 10), Vec3::Zero(), 2.0), Vec3::Zero(), 2.0);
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
  ASSERT_TRUE(a.step(flying("alpha", Vec3(0, 0, 10), Vec3(2, 0, 0), 0.0), Vec3(2, 0, 0), 0.0).active);
  // Bravo is now far behind and going away.
  a.on_neighbour("bravo", {Vec3(-60, 0, 10), Vec3(-2, 0, 0), 0.5, FlightState::FlyingAuto});
  const auto held = a.step(flying("alpha", Vec3(0, 0, 10), Vec3(2, 0, 0), 0.5), Vec3(2, 0, 0), 0.5);
  EXPECT_TRUE(held.active);
  EXPECT_EQ(held.other, "bravo");
  EXPECT_TRUE(held.velocity.isApprox(Vec3(2, 0, 0)));
  a.on_neighbour("bravo", {Vec3(-62, 0, 10), Vec3(-2, 0, 0), 1.6, FlightState::FlyingAuto});
  EXPECT_FALSE(a.step(flying("alpha", Vec3(0, 0, 10), Vec3(2, 0, 0), 1.6), Vec3(2, 0, 0), 1.6).active);
}

// A closed loop on one thread: drones with the simulator's velocity response (first order, 0.3 s,
// 4 m/s^2), each flying at 5 m/s to its goal, telemetry every `telemetry_every` 10 ms steps (10 Hz by
// default) with loss and delay, avoidance at 20 Hz.
struct Flight {
  double min_separation = 1e9;
  double last_arrival = 0.0;
  bool all_arrived = false;
};

Flight fly(const std::vector<Vec3>& starts, const std::vector<Vec3>& goals, bool avoid, double loss, double delay,
           int telemetry_every = 10) {
  const std::size_t n = starts.size();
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
  const double dt = 0.01;
  std::vector<double> arrived(n, -1.0);
  for (int k = 0; k < 6000; ++k) {
    const double t = k * dt;
    if (k % telemetry_every == 0) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!lost(rng)) link.push_back({t + delay, i, {p[i], v[i], t, FlightState::FlyingAuto}});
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
        const auto d = avoiders[i].step(flying(std::to_string(i), p[i], v[i], t), wanted, t);
        cmd[i] = avoid && d.active ? d.velocity : wanted;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 a = (cmd[i] - v[i]) / 0.3;
      if (a.norm() > 4.0) a *= 4.0 / a.norm();
      v[i] += a * dt;
      p[i] += v[i] * dt;
      if (arrived[i] < 0 && (p[i] - goals[i]).norm() < 1.0) arrived[i] = t;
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

}  // namespace
}  // namespace cf::avoidance
