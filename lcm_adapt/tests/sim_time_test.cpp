#include "lcm_adapt/sim_time.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>

namespace orchard::lcm_adapt {
namespace {

orchard::sim_clock_t tick(int64_t n, int64_t utime) {
  orchard::sim_clock_t t{};
  t.tick = n;
  t.utime = utime;
  t.period_s = 0.02;
  return t;
}

TEST(SimTime, NotFollowingIsTheWallClock) {
  const SimTime t;
  const auto wall = std::chrono::duration_cast<std::chrono::microseconds>(
                        std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_FALSE(t.following());
  EXPECT_NEAR(static_cast<double>(t.utime_us()), static_cast<double>(wall), 5e6);
}

TEST(SimTime, FollowsTheNewestTickOverLcmAndIgnoresStaleOnes) {
  const std::string url = "udpm://239.255.76.67:" + std::to_string(40000 + getpid() % 20000) + "?ttl=0";
  lcm::LCM rx(url), tx(url);
  ASSERT_TRUE(rx.good() && tx.good());
  SimTime t;
  t.follow(rx, url);
  EXPECT_TRUE(t.following());
  EXPECT_EQ(t.utime_us(), 0);  // nothing before the first tick
  const orchard::sim_clock_t a = tick(1, 1'600'000'000'000'000), b = tick(2, 1'600'000'000'020'000);
  tx.publish("SIM_CLOCK", &a);
  tx.publish("SIM_CLOCK", &b);
  for (int i = 0; i < 50 && t.ticks() < 2; ++i) rx.handleTimeout(100);
  EXPECT_EQ(t.utime_us(), 1'600'000'000'020'000);
  t.on_tick(a);  // older than the newest
  t.on_tick(tick(3, 0));  // no time
  EXPECT_EQ(t.utime_us(), 1'600'000'000'020'000);
  EXPECT_EQ(t.ticks(), 2);
}

TEST(SimTime, RefusedOnAUrlThatCanLeaveTheHost) {
  lcm::LCM lcm("memq://");
  SimTime t;
  EXPECT_THROW(t.follow(lcm, "udpm://239.255.76.67:7667?ttl=1"), std::invalid_argument);
  EXPECT_FALSE(t.following());
  EXPECT_TRUE(sim_time_refusal("udpm://239.255.76.67:7667").has_value());
  EXPECT_FALSE(sim_time_refusal("udpm://239.255.76.67:7667?recv_buf_size=9&ttl=0").has_value());
}

}  // namespace
}  // namespace orchard::lcm_adapt
