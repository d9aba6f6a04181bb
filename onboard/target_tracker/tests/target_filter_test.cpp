#include "cf/target_tracker/target_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace cf::tracker {
namespace {

// A target at 3 m/s along a curve, GPS fixes at 10 Hz with sigma = 2 m.
struct Track {
  static Vec3 truth(double t) { return {3.0 * t, 20.0 * std::sin(0.02 * t), 0.0}; }
  static Vec3 velocity(double t) { return {3.0, 0.4 * std::cos(0.02 * t), 0.0}; }
  std::vector<Fix> fixes;
  explicit Track(double seconds, unsigned seed = 11) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 2.0);
    std::uint64_t seq = 0;
    for (double t = 0; t < seconds; t += 0.1) fixes.push_back({++seq, t, truth(t) + Vec3(n(rng), n(rng), n(rng)), 2.0});
  }
};

struct Errors {
  double raw_rms = 0, filtered_rms = 0, velocity_rms = 0;
};

Errors measure(TargetFilter& f, const std::vector<Fix>& feed, double from) {
  double raw = 0, filt = 0, vel = 0;
  int n = 0;
  for (const auto& fix : feed) {
    f.add(fix);
    if (fix.stamp < from) continue;
    const auto e = f.estimate_at(fix.stamp);
    raw += (fix.position - Track::truth(fix.stamp)).squaredNorm();
    filt += (e->position - Track::truth(fix.stamp)).squaredNorm();
    vel += (e->velocity - Track::velocity(fix.stamp)).squaredNorm();
    ++n;
  }
  return {std::sqrt(raw / n), std::sqrt(filt / n), std::sqrt(vel / n)};
}

TEST(TargetFilter, HalvesThePositionErrorOfRawFixesAndFindsTheVelocityWithinThreeSeconds) {
  const Track track(60);
  TargetFilter f(FilterSettings{});
  const Errors e = measure(f, track.fixes, 3.0);
  EXPECT_LT(e.filtered_rms, e.raw_rms / 2.0) << "raw " << e.raw_rms << " filtered " << e.filtered_rms;
  EXPECT_LT(e.velocity_rms, 0.5);
}

TEST(TargetFilter, DuplicatedDelayedAndReorderedFixesGiveTheSameEstimate) {
  const Track track(30);
  TargetFilter clean(FilterSettings{});
  for (const auto& fix : track.fixes) clean.add(fix);
  // The same fixes, each sent twice, in shuffled blocks of five (up to 0.4 s late).
  std::vector<Fix> messy;
  for (std::size_t i = 0; i < track.fixes.size(); i += 5) {
    std::vector<Fix> block(track.fixes.begin() + static_cast<long>(i),
                           track.fixes.begin() + static_cast<long>(std::min(i + 5, track.fixes.size())));
    std::shuffle(block.begin(), block.end(), std::mt19937(static_cast<unsigned>(i)));
    for (const auto& b : block) messy.push_back(b), messy.push_back(b);
  }
  TargetFilter f(FilterSettings{});
  int duplicates = 0;
  for (const auto& fix : messy) duplicates += f.add(fix) == FixOutcome::Duplicate;
  EXPECT_EQ(duplicates, static_cast<int>(track.fixes.size()));
  const auto a = clean.estimate_at(30.0);
  const auto b = f.estimate_at(30.0);
  EXPECT_NEAR((a->position - b->position).norm(), 0.0, 1e-6);
  EXPECT_NEAR((a->velocity - b->velocity).norm(), 0.0, 1e-6);
}

TEST(TargetFilter, RejectsAnOutlierAndPredictsToTheTimeAsked) {
  TargetFilter f(FilterSettings{});
  std::uint64_t seq = 0;
  for (double t = 0; t < 10; t += 0.1) f.add({++seq, t, Vec3(2.0 * t, 0, 0), 0.5});
  EXPECT_EQ(f.add({++seq, 10.0, Vec3(20, 80, 0), 0.5}), FixOutcome::Outlier);
  const auto e = f.estimate_at(10.5);  // 0.5 s after the last good fix: latency compensation
  EXPECT_NEAR(e->position.x(), 2.0 * 10.5 - 0.2, 0.3);
  EXPECT_NEAR(e->velocity.x(), 2.0, 0.1);
  EXPECT_FALSE(e->stale);
  EXPECT_TRUE(f.estimate_at(13.0)->stale);
}

TEST(TargetFilter, TheReceiversVelocityGivesTheCourseSeveralTimesBetterThanPositionsAlone) {
  // Arrange: the same track, its fixes once without and once with a Doppler velocity of sigma 0.1 m/s.
  const Track track(60);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 0.1);
  std::vector<Fix> with_velocity = track.fixes;
  for (auto& f : with_velocity) {
    f.velocity = Track::velocity(f.stamp) + Vec3(n(rng), n(rng), n(rng));
    f.velocity_sigma = 0.1;
  }
  TargetFilter positions(FilterSettings{}), doppler(FilterSettings{});
  // Act
  const Errors a = measure(positions, track.fixes, 3.0);
  const Errors b = measure(doppler, with_velocity, 3.0);
  // Assert: the velocity within its measurement's accuracy (0.1 m/s per axis: 0.17 in 3-D), and the
  // position better too, since the filter now knows how the target moved between fixes.
  EXPECT_LT(b.velocity_rms, 0.17) << "positions alone " << a.velocity_rms;
  EXPECT_GT(a.velocity_rms, 3.0 * b.velocity_rms);
  EXPECT_LT(b.filtered_rms, 0.7 * a.filtered_rms);
}

TEST(TargetFilter, AFixWithAnImpossibleVelocityIsRejected) {
  TargetFilter f(FilterSettings{});
  std::uint64_t seq = 0;
  for (double t = 0; t < 10; t += 0.1) {
    Fix fix{++seq, t, Vec3(2.0 * t, 0, 0), 0.5};
    fix.velocity = Vec3(2, 0, 0);
    f.add(fix);
  }
  Fix bad{++seq, 10.0, Vec3(20, 0, 0), 0.5};  // where it should be, moving at 30 m/s north
  bad.velocity = Vec3(2, 30, 0);
  EXPECT_EQ(f.add(bad), FixOutcome::Outlier);
  EXPECT_NEAR(f.estimate_at(10.0)->velocity.y(), 0.0, 0.05);
}

TEST(TargetFilter, RestartsWhenTheTargetReallyJumped) {
  TargetFilter f(FilterSettings{});
  std::uint64_t seq = 0;
  for (double t = 0; t < 5; t += 0.1) f.add({++seq, t, Vec3(0, 0, 0), 0.5});
  for (double t = 5; t < 6; t += 0.1) f.add({++seq, t, Vec3(100, 0, 0), 0.5});  // it is over there now
  EXPECT_NEAR(f.estimate_at(6.0)->position.x(), 100.0, 1.0);
}

}  // namespace
}  // namespace cf::tracker
