#include "cf/common/clock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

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

TEST(ProcessStart, IsWhenTheProcessWasForkedNotWhenItAsks) {
  // Arrange: a child that asks 300 ms after it was forked.
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::int64_t before_fork = wall_now_ns();
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const std::int64_t answer[2] = {process_start_wall_ns(), wall_now_ns()};
    const bool written = ::write(fds[1], answer, sizeof answer) == static_cast<ssize_t>(sizeof answer);
    ::_exit(written ? 0 : 1);
  }
  // Act
  std::int64_t answer[2] = {0, 0};
  const bool read = ::read(fds[0], answer, sizeof answer) == static_cast<ssize_t>(sizeof answer);
  ::waitpid(pid, nullptr, 0);
  // Assert: its start is the fork (the kernel counts in 10 ms ticks), 300 ms before it asked.
  ASSERT_TRUE(read);
  EXPECT_NEAR(static_cast<double>(answer[0] - before_fork) * 1e-9, 0.0, 0.03);
  EXPECT_GE(static_cast<double>(answer[1] - answer[0]) * 1e-9, 0.27);
}

}  // namespace
}  // namespace cf
