#include "common/clock.hpp"

#include <gtest/gtest.h>

#include <ctime>
#include <thread>
#include <vector>

namespace orchard::common {
namespace {

TEST(Clock, SteadyAndWallAgreeWithTheKernelClocks) {
  const SteadyClock steady;
  const WallClock wall;
  timespec a{}, b{};
  clock_gettime(CLOCK_MONOTONIC, &a);
  const int64_t s = steady.now_ns();
  clock_gettime(CLOCK_REALTIME, &b);
  const int64_t w = wall.now_ns();
  EXPECT_GE(s, a.tv_sec * 1'000'000'000LL + a.tv_nsec);
  EXPECT_GE(w, b.tv_sec * 1'000'000'000LL + b.tv_nsec);
  EXPECT_LT(w - (b.tv_sec * 1'000'000'000LL + b.tv_nsec), 1'000'000'000LL);
  EXPECT_GT(steady.now_s(), 0.0);
}

TEST(Clock, SteadyNeverGoesBack) {
  const SteadyClock c;
  int64_t last = c.now_ns();
  for (int i = 0; i < 10000; ++i) {
    const int64_t t = c.now_ns();
    ASSERT_GE(t, last);
    last = t;
  }
}

TEST(Clock, SimClockMovesOnlyWhenTold) {
  SimClock c(5'000'000'000);
  EXPECT_EQ(c.now_ns(), 5'000'000'000);
  EXPECT_DOUBLE_EQ(c.now_s(), 5.0);
  c.advance_ns(250'000'000);
  EXPECT_DOUBLE_EQ(c.now_s(), 5.25);
  c.set_ns(1);
  EXPECT_EQ(c.now_ns(), 1);
}

TEST(Clock, SimClockAdvancesAreNotLostAcrossThreads) {
  SimClock c;
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&c] {
      for (int i = 0; i < 10000; ++i) c.advance_ns(1);
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(c.now_ns(), 40000);
}

TEST(Clock, UsableThroughTheInterface) {
  SimClock sim(42);
  const Clock& c = sim;
  EXPECT_EQ(c.now_ns(), 42);
}

}  // namespace
}  // namespace orchard::common
