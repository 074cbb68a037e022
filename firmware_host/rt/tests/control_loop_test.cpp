#include "firmware_host/rt/control_loop.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "firmware_host/rt/tests/loop_fixture.hpp"

namespace orchard::firmware {
namespace {

using testing::LoopFixture;
constexpr int64_t kPeriodNs = 20'000'000;

TEST(ControlLoop, OneFramePerCycleAndTelemetry) {
  LoopFixture fx;
  int64_t t = 1'000'000'000;
  for (int i = 0; i < 10; ++i, t += kPeriodNs) {
    fx.feed(t);
    fx.loop->cycle(t, 1000);
  }
  const auto cmds = fx.drain();
  ASSERT_EQ(cmds.size(), 10u);
  for (const auto& c : cmds) EXPECT_EQ(c.linear_mps, 0.0);  // IDLE
  int n = 0;
  while (auto rec = fx.loop->telemetry().try_pop()) {
    EXPECT_EQ(rec->cycle, n++);
    EXPECT_EQ(rec->out.state, ControllerState::kIdle);
    EXPECT_TRUE(rec->gnss_present);
  }
  EXPECT_EQ(n, 10);
  EXPECT_EQ(fx.loop->status().read()->stats.cycles, 10);
}

TEST(ControlLoop, StartRequestDrivesThenEstopZeroes) {
  LoopFixture fx;
  fx.set_path(3);
  int64_t t = 1'000'000'000;
  double x = 0.0;
  fx.loop->requests().try_push({Request::kStart, 3});
  double v = 0.0;
  for (int i = 0; i < 100; ++i, t += kPeriodNs) {
    fx.feed(t, x);
    fx.loop->cycle(t, 0);
    const auto cmds = fx.drain();
    ASSERT_EQ(cmds.size(), 1u);
    v = cmds[0].linear_mps;
    x += v * 0.02;
  }
  EXPECT_GT(v, 0.5);
  EXPECT_EQ(fx.loop->status().read()->state, ControllerState::kFollowing);
  fx.estop.set_pressed(true);
  fx.feed(t, x);
  fx.loop->cycle(t, 0);
  EXPECT_EQ(fx.drain().at(0).linear_mps, 0.0);
  for (int i = 0; i < 10; ++i) {  // the status is refreshed 5 times a second
    t += kPeriodNs;
    fx.feed(t, x);
    fx.loop->cycle(t, 0);
  }
  EXPECT_EQ(fx.loop->status().read()->state, ControllerState::kEstop);
  EXPECT_TRUE(fx.loop->status().read()->estop_active);
}

TEST(ControlLoop, ChassisEstopStateIsEstop) {
  LoopFixture fx;
  int64_t t = 1'000'000'000;
  fx.feed(t, 0.0, 1);
  for (int i = 0; i < 10; ++i) fx.loop->cycle(t + i * kPeriodNs, 0);
  EXPECT_EQ(fx.loop->status().read()->state, ControllerState::kEstop);
}

TEST(ControlLoop, CanWriteFailuresFault) {
  LoopFixture fx;
  fx.set_path(1);
  ::close(fx.peer);  // the bus goes away: every write fails
  fx.peer = -1;
  int64_t t = 1'000'000'000;
  for (int i = 0; i < 10; ++i, t += kPeriodNs) {
    fx.feed(t);
    fx.loop->cycle(t, 0);
  }
  const auto s = fx.loop->status().read();
  EXPECT_EQ(s->state, ControllerState::kFault);
  EXPECT_EQ(s->fault, FaultReason::kCanWriteFailed);
}

TEST(ControlLoop, RunHoldsRateAndStopsWithZero) {
  for (const double rate : {100.0, 200.0}) {
    LoopFixture fx(rate);
    std::atomic<bool> stop{false};
    std::atomic<bool> feeding{true};
    std::thread feeder([&] {
      common::SteadyClock clock;
      while (feeding) {
        fx.feed(clock.now_ns());
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
    std::thread rt([&] { fx.loop->run(stop); });
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    stop = true;
    rt.join();
    feeding = false;
    feeder.join();
    const auto s = fx.loop->status().read();
    // The loop ran and never outpaced its absolute deadlines. How closely it holds the rate
    // under load is the jitter benchmark's figure, not a test assertion (a loaded CI machine
    // starves threads for tens of milliseconds).
    EXPECT_GT(s->stats.cycles, 0) << rate;
    EXPECT_LT(s->stats.cycles, 0.5 * rate * 1.3 + 5) << rate;
    const auto cmds = fx.drain();
    ASSERT_FALSE(cmds.empty());
    EXPECT_EQ(cmds.back().linear_mps, 0.0);
  }
}

}  // namespace
}  // namespace orchard::firmware
