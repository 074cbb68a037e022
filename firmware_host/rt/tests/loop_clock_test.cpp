#include "firmware_host/rt/loop_clock.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "firmware_host/rt/tests/loop_fixture.hpp"

namespace orchard::firmware {
namespace {

constexpr int64_t kT0 = 1'700'000'000'000'000'000;  // a UTC-like start [ns]
constexpr int64_t kPeriod = 20'000'000;

double wall_s(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(LockstepClock, TimeMovesOnlyWithReleasedTicks) {
  LockstepClock clock({});
  EXPECT_FALSE(clock.started());
  EXPECT_EQ(clock.now_ns(), 0);
  clock.cycle_done(kT0 + kPeriod);  // the loop's first deadline
  EXPECT_TRUE(clock.announce({1, kT0, 0, 0}));
  EXPECT_EQ(clock.now_ns(), kT0);
  EXPECT_FALSE(clock.announce({1, kT0, 0, 0}));  // a repeat releases nothing new
  // No cycle due at kT0: acknowledged at once.
  EXPECT_EQ(clock.wait_ack(0.01), std::optional<int64_t>(1));
  EXPECT_EQ(clock.sleep_until(kT0), WaitResult::kReached);
  // The deadline's tick is acknowledged only when the loop says its cycle is done.
  EXPECT_TRUE(clock.announce({2, kT0 + kPeriod, 0, 0}));
  EXPECT_EQ(clock.sleep_until(kT0 + kPeriod), WaitResult::kReached);
  EXPECT_EQ(clock.wait_ack(0.01), std::nullopt);
  clock.cycle_done(kT0 + 2 * kPeriod);
  EXPECT_EQ(clock.wait_ack(0.01), std::optional<int64_t>(2));
}

TEST(LockstepClock, ATickWaitsForItsInputsAndStampsThemWithItsTime) {
  LockstepClock clock({.stall_timeout_s = 2.0, .consume_timeout_s = 5.0});
  clock.cycle_done(kT0 + kPeriod);
  std::atomic<bool> released{false};
  std::thread sim([&] {
    clock.announce({1, kT0, 10, 2});  // 10 serial bytes and 2 frames were written up to kT0
    released = true;
  });
  // The reader's data belongs to tick 1: its stamp is tick 1's time.
  EXPECT_EQ(clock.receipt_ns(InputStream::kSerial, 10), kT0);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(released.load());  // nothing consumed yet
  clock.consumed(InputStream::kSerial, 10);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(released.load());  // the CAN frames are still missing
  EXPECT_EQ(clock.receipt_ns(InputStream::kCan, 2), kT0);
  clock.consumed(InputStream::kCan, 2);
  sim.join();
  EXPECT_TRUE(released.load());
  EXPECT_EQ(clock.now_ns(), kT0);
  EXPECT_EQ(clock.late_releases(), 0);
}

TEST(LockstepClock, InputsThatNeverArriveReleaseLateAndAreCounted) {
  LockstepClock clock({.stall_timeout_s = 2.0, .consume_timeout_s = 0.05});
  EXPECT_TRUE(clock.announce({1, kT0, 100, 0}));
  EXPECT_EQ(clock.now_ns(), kT0);
  EXPECT_EQ(clock.late_releases(), 1);
}

TEST(LockstepClock, AStoppedClockStallsInsteadOfHanging) {
  LockstepClock clock({.stall_timeout_s = 0.2, .consume_timeout_s = 0.05, .start_timeout_s = 0.2});
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(clock.wait_start(), WaitResult::kStalled);
  EXPECT_GE(wall_s(t0), 0.19);
  clock.announce({1, kT0, 0, 0});
  EXPECT_EQ(clock.wait_start(), WaitResult::kReached);
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_EQ(clock.sleep_until(kT0 + kPeriod), WaitResult::kStalled);
  EXPECT_GE(wall_s(t1), 0.19);
  EXPECT_LT(wall_s(t1), 5.0);
}

// The control loop on the lockstep clock: it cycles once per tick at its deadlines, each tick
// is acknowledged after its cycle, and when the ticks stop it faults "clock stalled", commands
// zero and ends its run.
TEST(LockstepClock, ControlLoopCyclesPerTickThenFaultsWhenTheClockStops) {
  LockstepClock clock({.stall_timeout_s = 0.3, .consume_timeout_s = 0.05, .start_timeout_s = 5.0});
  testing::LoopFixture fx;
  LoopConfig lc;
  lc.rate_hz = 50.0;
  ControlLoop loop(lc, ControllerConfig{}, *fx.can, fx.protocol, fx.estop, clock, &clock);
  std::atomic<bool> stop{false};
  std::thread rt([&] { loop.run(stop); });
  const int kTicks = 25;
  for (int k = 1; k <= kTicks; ++k) {
    ASSERT_TRUE(clock.announce({k, kT0 + (k - 1) * kPeriod, 0, 0}));
    // The simulator's side: wait for this tick's acknowledgement before the next.
    std::optional<int64_t> ack;
    for (int i = 0; i < 100 && (!ack || *ack < k); ++i) ack = clock.wait_ack(0.05);
    ASSERT_TRUE(ack && *ack == k) << "tick " << k;
  }
  // Deadlines fall on ticks 2..kTicks: one cycle each, no overrun.
  EXPECT_EQ(loop.cycles(), kTicks - 1);
  // Now the ticks stop.
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 200 && !loop.ended(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_TRUE(loop.ended());
  EXPECT_LT(wall_s(t0), 2.0);
  rt.join();
  const auto s = loop.status().read();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->state, ControllerState::kFault);
  EXPECT_EQ(s->fault, FaultReason::kClockStalled);
  EXPECT_STREQ(to_string(s->fault), "clock stalled");
  EXPECT_EQ(s->stats.overruns, 0);
  const auto cmds = fx.drain();
  ASSERT_FALSE(cmds.empty());
  EXPECT_EQ(cmds.back().linear_mps, 0.0);
  EXPECT_EQ(cmds.back().angular_radps, 0.0);
  // Its telemetry is stamped with simulated time.
  int64_t last = 0;
  while (auto rec = loop.telemetry().try_pop()) last = rec->wall_utime_us;
  EXPECT_EQ(last, (kT0 + (kTicks - 1) * kPeriod) / 1000);
}

}  // namespace
}  // namespace orchard::firmware
