#pragma once
/// Clock abstraction: the real steady clock, or a simulated clock driven by replay and tests.

#include <atomic>
#include <cstdint>
#include <ctime>

namespace orchard::common {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Monotonic time [ns].
  virtual int64_t now_ns() const = 0;
  double now_s() const { return static_cast<double>(now_ns()) * 1e-9; }
};

/// A kernel clock read as ns (vDSO for the clocks below: no system call, no allocation).
inline int64_t kernel_clock_ns(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/// CLOCK_MONOTONIC; safe to call from the real-time loop.
class SteadyClock final : public Clock {
 public:
  int64_t now_ns() const override { return kernel_clock_ns(CLOCK_MONOTONIC); }
};

/// Wall clock (CLOCK_REALTIME), for LCM utime stamps [ns].
class WallClock final : public Clock {
 public:
  int64_t now_ns() const override { return kernel_clock_ns(CLOCK_REALTIME); }
};

/// A clock that only moves when told to; thread-safe reads.
class SimClock final : public Clock {
 public:
  explicit SimClock(int64_t start_ns = 0) : now_ns_(start_ns) {}
  int64_t now_ns() const override { return now_ns_.load(std::memory_order_acquire); }
  void set_ns(int64_t t_ns) { now_ns_.store(t_ns, std::memory_order_release); }
  void advance_ns(int64_t dt_ns) { now_ns_.fetch_add(dt_ns, std::memory_order_acq_rel); }

 private:
  std::atomic<int64_t> now_ns_;
};

}  // namespace orchard::common
