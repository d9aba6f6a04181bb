#include "cf/common/clock.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace cf {
namespace {

TEST(ScaledClock, RunsRateTimesFasterThanTheWallClock) {
  const ScaledClock clock(wall_now_ns(), 4.0);
  const double t0 = clock.now();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const double elapsed = clock.now() - t0;
  EXPECT_NEAR(elapsed, 0.8, 0.12);
}

TEST(ScaledClock, WallAtInvertsNow) {
  const std::int64_t epoch = wall_now_ns() - 1'000'000'000;  // mission started 1 s ago (wall)
  const ScaledClock clock(epoch, 2.0);
  const auto wall = clock.wall_at(10.0);  // 10 mission seconds = 5 wall seconds after the epoch
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wall.time_since_epoch()).count();
  EXPECT_EQ(ns - epoch, 5'000'000'000);
}

}  // namespace
}  // namespace cf
