#include "firmware_host/rt/handoff.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "firmware_host/rt/loop_stats.hpp"

namespace orchard::firmware {
namespace {

struct Pair {
  int64_t a = 0;
  int64_t b = 0;  // always -a: a torn read would show
  double pad[6] = {};
};

TEST(Seqlock, ConcurrentReadsAreNeverTorn) {
  Seqlock<Pair> lock;
  EXPECT_FALSE(lock.try_read().has_value());
  std::atomic<bool> done{false};
  std::atomic<int64_t> reads{0};
  std::thread writer([&] {
    int64_t i = 1;
    for (; i <= 200000 || reads.load() < 1000; ++i) lock.write(Pair{i, -i, {}});
    lock.write(Pair{i, -i, {}});
    done = true;
  });
  int64_t last = 0;
  while (!done) {
    if (auto p = lock.try_read()) {
      ASSERT_EQ(p->a, -p->b);
      ASSERT_GE(p->a, last);  // never goes back in time
      last = p->a;
      ++reads;
    }
  }
  writer.join();
  EXPECT_GT(reads, 0);
  EXPECT_GE(lock.read()->a, 200001);
}

TEST(SpscRing, OrderAndOverflow) {
  SpscRing<int, 8> ring;
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(ring.try_push(i));
  EXPECT_FALSE(ring.try_push(99));
  EXPECT_EQ(ring.dropped(), 1);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(ring.try_pop().value(), i);
  EXPECT_FALSE(ring.try_pop().has_value());
}

TEST(SpscRing, ConcurrentTransferKeepsEverything) {
  SpscRing<int64_t, 64> ring;
  constexpr int64_t kN = 200000;
  std::thread producer([&] {
    for (int64_t i = 0; i < kN;) {
      if (ring.try_push(i)) ++i;
    }
  });
  int64_t expect = 0;
  while (expect < kN) {
    if (auto v = ring.try_pop()) {
      ASSERT_EQ(*v, expect);
      ++expect;
    }
  }
  producer.join();
}

TEST(TripleBuffer, ReaderSeesNewestAndNeverTheWriterSlot) {
  TripleBuffer<int> tb;
  EXPECT_FALSE(tb.update());
  tb.back() = 1;
  tb.publish();
  tb.back() = 2;
  tb.publish();
  EXPECT_TRUE(tb.update());
  EXPECT_EQ(tb.front(), 2);  // the newest, 1 was superseded
  EXPECT_FALSE(tb.update());
  EXPECT_EQ(tb.front(), 2);
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (int i = 3; i < 100000; ++i) {
      tb.back() = i;
      tb.publish();
    }
    done = true;
  });
  int last = 2;
  while (!done) {
    if (tb.update()) {
      ASSERT_GE(tb.front(), last);
      last = tb.front();
    }
  }
  writer.join();
  tb.update();
  EXPECT_EQ(tb.front(), 99999);
}

TEST(LatencyHistogram, PercentilesOfKnownData) {
  LatencyHistogram h;
  for (int i = 1; i <= 100; ++i) h.add_ns(i * 1000);  // 1..100 us
  EXPECT_DOUBLE_EQ(h.percentile_us(0.5), 50.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(0.99), 99.0);
  EXPECT_DOUBLE_EQ(h.max_us(), 100.0);
  h.add_ns(50'000'000);  // beyond the last bin
  EXPECT_DOUBLE_EQ(h.percentile_us(1.0), 50000.0);
}

}  // namespace
}  // namespace orchard::firmware
