// Zero heap allocations over 10,000 loop cycles: a counting global operator new.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "firmware_host/rt/tests/loop_fixture.hpp"

namespace {
std::atomic<int64_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace orchard::firmware {
namespace {

// Every tracking mode: the default (LQR on the estimator), pure pursuit on the estimator and
// the paper's pure pursuit on the raw fix.
void ten_thousand_cycles_following_a_path(const ControllerConfig& config) {
  testing::LoopFixture fx(50.0, config);
  fx.set_path(5, 400.0);
  fx.loop->requests().try_push({Request::kStart, 5});
  int64_t t = 1'000'000'000;
  double x = 0.0;
  // Warm-up cycle outside the count (first-touch of lazily initialised library state).
  fx.feed(t, x);
  fx.loop->cycle(t, 0);
  const int64_t before = g_allocations.load();
  int64_t telemetry = 0;
  for (int i = 0; i < 10000; ++i) {
    t += 20'000'000;
    fx.feed(t, x);  // seqlock writes: also allocation-free
    fx.loop->cycle(t, 500);
    // Drain the rings and socket like the publisher would, without allocating; the robot
    // moves by the command it got.
    while (fx.loop->telemetry().try_pop()) ++telemetry;
    can_frame f{};
    while (::recv(fx.peer, &f, sizeof(f), 0) > 0) {
      if (auto m = decode_motion_command(f)) x += m->linear_mps * 0.02;
    }
    if (i == 5000) fx.loop->requests().try_push({Request::kPause, 0});
    if (i == 6000) fx.loop->requests().try_push({Request::kResume, 0});
  }
  const int64_t after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(telemetry, 10001);  // with the warm-up cycle's record
  const auto s = fx.loop->status().read();
  EXPECT_EQ(s->state, ControllerState::kFollowing) << to_string(s->fault);
}

TEST(NoAlloc, TenThousandCyclesFollowingAPath) {
  ten_thousand_cycles_following_a_path(ControllerConfig{});
}

TEST(NoAlloc, TenThousandCyclesPurePursuitOnTheEstimator) {
  ControllerConfig c;
  c.law = TrackingLaw::kPurePursuit;
  ten_thousand_cycles_following_a_path(c);
}

TEST(NoAlloc, TenThousandCyclesThePapersPurePursuitOnTheRawFix) {
  ten_thousand_cycles_following_a_path(paper_controller_config());
}

}  // namespace
}  // namespace orchard::firmware
