#include "cf/components/event_loop.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace cf {
namespace {

TEST(EventLoop, OneShotTimersFireInMissionTimeOrder) {
  // Arrange: a 10x clock, three timers set out of order.
  const ScaledClock clock(wall_now_ns(), 10.0);
  EventLoop loop(clock);
  std::vector<int> order;
  std::vector<double> fired_at;
  loop.at(1.5, [&] {
    order.push_back(3), fired_at.push_back(clock.now());
    loop.stop();
  });
  loop.at(0.5, [&] { order.push_back(1), fired_at.push_back(clock.now()); });
  loop.at(1.0, [&] { order.push_back(2), fired_at.push_back(clock.now()); });
  // Act
  const auto t0 = std::chrono::steady_clock::now();
  loop.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Assert: order kept, each on time (mission seconds), 1.5 mission s took ~0.15 wall s.
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3}));
  // Never early; late by at most 10 ms of wall (the suite runs two tests per core).
  EXPECT_GE(fired_at[0], 0.5 - 1e-3);
  EXPECT_LT(fired_at[0], 0.6);
  EXPECT_GE(fired_at[2], 1.5 - 1e-3);
  EXPECT_LT(fired_at[2], 1.6);
  EXPECT_GE(wall, 0.15 - 1e-3);
  EXPECT_LT(wall, 0.2);
}

TEST(EventLoop, PeriodicTimerKeepsItsRateAndCanBeCancelled) {
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  int ticks = 0;
  const auto id = loop.every(0.02, [&] { ++ticks; });
  loop.at(0.205, [&] { loop.cancel(id); });
  loop.at(0.3, [&] { loop.stop(); });
  loop.run();
  EXPECT_GE(ticks, 9);
  EXPECT_LE(ticks, 11);
}

TEST(EventLoop, CountsThePeriodicTicksThatFireMoreThanAPeriodLate) {
  // Arrange: a 50 ms timer whose third tick blocks the loop for 300 ms.
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  int ticks = 0;
  std::vector<double> fired_at;
  loop.every(0.05, [&] {
    fired_at.push_back(clock.now());
    if (++ticks == 3) std::this_thread::sleep_for(std::chrono::milliseconds(300));
  });
  loop.at(0.6, [&] { loop.stop(); });
  // Act
  loop.run();
  // Assert: the fourth tick, due 50 ms after the third began, fired 250 ms late; the loop then skipped
  // the missed slots (no burst of catch-up ticks, no second tick at once: next at 0.5 s, in phase), so
  // no other tick missed its slot on an idle machine.
  const auto l = loop.lateness();
  EXPECT_EQ(l.periodic_ticks, static_cast<std::uint64_t>(ticks));
  EXPECT_GE(l.late_ticks, 1u);
  EXPECT_LE(l.late_ticks, 2u);
  EXPECT_NEAR(l.worst, 0.25, 0.05);
  EXPECT_NEAR(l.worst_at, 0.45, 0.05);
  EXPECT_LE(ticks, 7);  // 0.05 0.10 0.15 (blocks) 0.45 0.50 0.55 [0.60]: 12 at 50 ms, the block cost five
  for (std::size_t i = 1; i < fired_at.size(); ++i) EXPECT_GT(fired_at[i] - fired_at[i - 1], 0.025) << i;
}

TEST(EventLoop, PostedTasksRunOnTheLoopThread) {
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  std::thread::id ran_on;
  std::thread poster([&] {
    loop.post([&] {
      ran_on = std::this_thread::get_id();
      loop.stop();
    });
  });
  loop.run();
  poster.join();
  EXPECT_EQ(ran_on, std::this_thread::get_id());
}

TEST(LoopThread, RunsTheTimersOfEveryLoopOnItInMissionTimeOrderOnOneThread) {
  // Arrange: two loops on one thread, their timers interleaved. Real time: the suite runs two tests per
  // core, and a wake-up a few ms late is common there (on a 10x clock 3 ms of wall were 0.03 s).
  const ScaledClock clock(wall_now_ns(), 1.0);
  LoopThread thread;
  EventLoop a(clock, thread);
  EventLoop b(clock, thread);
  std::vector<std::pair<char, double>> fired;
  std::vector<std::thread::id> on;
  const auto note = [&](char who) {
    fired.emplace_back(who, clock.now());
    on.push_back(std::this_thread::get_id());
  };
  a.at(0.2, [&] { note('a'); });
  b.at(0.1, [&] { note('b'); });
  b.at(0.4, [&] { note('b'); });
  a.at(0.3, [&] { note('a'); });
  a.at(0.5, [&] { a.stop(); });
  b.at(0.6, [&] { b.stop(); });
  // Act
  thread.run();  // returns once both stopped
  // Assert: b a a b at 0.1 0.2 0.3 0.4 mission s, all on the calling thread.
  ASSERT_EQ(fired.size(), 4u);
  EXPECT_EQ(std::string({fired[0].first, fired[1].first, fired[2].first, fired[3].first}), "baab");
  for (std::size_t i = 0; i < fired.size(); ++i) {
    const double due = 0.1 * static_cast<double>(i + 1);
    EXPECT_GE(fired[i].second, due - 1e-3);  // never early
    EXPECT_LT(fired[i].second, due + 0.03);
  }
  for (const auto& id : on) EXPECT_EQ(id, std::this_thread::get_id());
  EXPECT_EQ(thread.loops(), 2u);
}

TEST(LoopThread, ATaskOneLoopPostsToAnotherOnItsThreadRunsWithoutAWakeAndEachKeepsItsOwnLateness) {
  // Arrange: a 20 ms timer on `a` that posts to `b` (a sample one hosted component writes to another);
  // `b` also has a 50 ms timer whose first tick blocks the thread for 120 ms.
  const ScaledClock clock(wall_now_ns(), 1.0);
  LoopThread thread;
  EventLoop a(clock, thread);
  EventLoop b(clock, thread);
  int posted = 0, received = 0, b_ticks = 0;
  a.every(0.02, [&] {
    ++posted;
    b.post([&] { ++received; });
  });
  b.every(0.05, [&] {
    if (++b_ticks == 1) std::this_thread::sleep_for(std::chrono::milliseconds(120));
  });
  a.at(0.41, [&] { a.stop(); });
  b.at(0.42, [&] { b.stop(); });
  // Act
  thread.run();
  // Assert: every post ran; the block made a's next tick late (by ~0.1 s: 5 slots) and b's (by ~0.07 s:
  // one slot), each counted on its own loop.
  EXPECT_EQ(received, posted);
  EXPECT_GE(posted, 14);  // 20 slots in 0.41 s, about 5 lost to the block
  const auto la = a.lateness(), lb = b.lateness();
  EXPECT_EQ(la.periodic_ticks, static_cast<std::uint64_t>(posted));
  EXPECT_EQ(lb.periodic_ticks, static_cast<std::uint64_t>(b_ticks));
  EXPECT_GE(la.late_ticks, 1u);
  EXPECT_NEAR(la.worst, 0.1, 0.04);
  EXPECT_NEAR(lb.worst, 0.07, 0.04);
}

TEST(LoopThread, AStoppedLoopRunsNothingMoreWhileTheOthersOnItsThreadGoOn) {
  const ScaledClock clock(wall_now_ns(), 10.0);
  LoopThread thread;
  EventLoop a(clock, thread);
  EventLoop b(clock, thread);
  int a_ticks = 0, b_ticks = 0;
  a.every(0.1, [&] { ++a_ticks; });
  b.every(0.1, [&] { ++b_ticks; });
  b.at(0.35, [&] { a.stop(); });
  b.at(1.05, [&] { b.stop(); });
  thread.run();
  EXPECT_EQ(a_ticks, 3);  // 0.1 0.2 0.3
  EXPECT_EQ(b_ticks, 10);
}

TEST(EventLoop, APostWithinADeadlineWaitsForTheNextWakeOrItsDeadlineNotLonger) {
  // Arrange: real time; a loop whose only timer is at 0.10 s, and a task posted at 0 to run within 0.30 s
  // (so it runs at the timer's wake, before the timer), then one posted at 0.15 s within 0.10 s with no
  // timer left before 0.40 s (it runs at its deadline, 0.25 s).
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  std::vector<std::pair<std::string, double>> ran;
  const auto note = [&](const std::string& what) { ran.emplace_back(what, clock.now()); };
  loop.post_within(0.30, [&] { note("first"); });
  loop.at(0.10, [&] { note("timer"); });
  loop.at(0.40, [&] { loop.stop(); });
  // Act: the second post comes from another thread (a DDS thread's sample) while the loop sleeps.
  std::thread dds([&] {
    std::this_thread::sleep_until(clock.wall_at(0.15));
    loop.post_within(0.10, [&] { note("second"); });
  });
  loop.run();
  dds.join();
  // Assert: first ran at once (the thread had not waited yet) or at the timer, never after it; second at
  // its deadline, not at once.
  ASSERT_EQ(ran.size(), 3u);
  EXPECT_EQ(ran[0].first, "first");
  EXPECT_LT(ran[0].second, 0.10 + 0.02);
  EXPECT_EQ(ran[1].first, "timer");
  EXPECT_EQ(ran[2].first, "second");
  EXPECT_GE(ran[2].second, 0.25 - 1e-3);
  EXPECT_LT(ran[2].second, 0.25 + 0.03);
}

}  // namespace
}  // namespace cf
