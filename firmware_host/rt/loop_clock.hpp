#pragma once
/// The loop's clock source. The control loop differs between the robot and a lockstep
/// simulation only here (ROS's use_sim_time, for LCM):
///  - MonotonicLoopClock: CLOCK_MONOTONIC and clock_nanosleep to absolute deadlines. The
///    default, and the only clock on the robot.
///  - LockstepClock: simulated time released tick by tick by the simulator (SIM_CLOCK). A tick
///    is released once the input threads have consumed every byte and frame the simulator
///    wrote up to it; the loop wakes when the released time reaches its deadline and
///    acknowledges the tick when its cycle is done, and only then does the simulator advance.
///    So a run gives the same result on a fast or a slow machine. A wall-clock watchdog turns a
///    clock that stops into kStalled (the loop faults "clock stalled"), never a hang.
/// sleep_until(), cycle_done() and now_ns() are real-time safe (no allocation, no lock; the
/// lockstep clock waits on a futex).

#include <atomic>
#include <cstdint>
#include <optional>

#include "common/clock.hpp"

namespace orchard::firmware {

/// The input streams whose delivery a lockstep tick waits for.
enum class InputStream { kSerial = 0, kCan = 1 };

enum class WaitResult { kReached, kStalled };

class LoopClock : public common::Clock {
 public:
  /// Blocks until now_ns() >= deadline_ns; kStalled when the clock stopped moving.
  virtual WaitResult sleep_until(int64_t deadline_ns) = 0;
  /// Blocks until the clock runs (the lockstep clock: its first tick); kStalled if it never does.
  virtual WaitResult wait_start() { return WaitResult::kReached; }
  /// The loop finished its cycle; its next one is due at `next_deadline_ns`.
  virtual void cycle_done(int64_t next_deadline_ns) { (void)next_deadline_ns; }
  /// Receipt time for input that brings `stream`'s consumed total to `total` (call before
  /// handing the data on); then consumed() once it has been handed on.
  virtual int64_t receipt_ns(InputStream stream, int64_t total) {
    (void)stream;
    (void)total;
    return now_ns();
  }
  virtual void consumed(InputStream stream, int64_t total) {
    (void)stream;
    (void)total;
  }
};

class MonotonicLoopClock final : public LoopClock {
 public:
  int64_t now_ns() const override { return steady_.now_ns(); }
  WaitResult sleep_until(int64_t deadline_ns) override;

 private:
  common::SteadyClock steady_;
};

struct LockstepConfig {
  double stall_timeout_s = 2.0;    ///< no tick for this long (wall) -> kStalled [s]
  double consume_timeout_s = 0.5;  ///< longest wait for the inputs of a tick (wall) [s]
  double start_timeout_s = 30.0;   ///< longest wait for the first tick (wall) [s]
};

/// One SIM_CLOCK tick as the simulator announced it.
struct ClockTick {
  int64_t tick = 0;
  int64_t t_ns = 0;          ///< simulated time [ns]
  int64_t serial_bytes = 0;  ///< bytes written to the receiver port up to this tick
  int64_t can_frames = 0;    ///< CAN frames sent to the controller up to this tick
};

class LockstepClock final : public LoopClock {
 public:
  explicit LockstepClock(const LockstepConfig& config);

  int64_t now_ns() const override { return released_ns_.load(std::memory_order_acquire); }
  WaitResult sleep_until(int64_t deadline_ns) override;
  WaitResult wait_start() override;
  void cycle_done(int64_t next_deadline_ns) override;
  int64_t receipt_ns(InputStream stream, int64_t total) override;
  void consumed(InputStream stream, int64_t total) override;

  /// From the SIM_CLOCK subscriber: waits (at most consume_timeout_s) until the inputs of the
  /// tick are consumed, then releases it. Returns false for a repeated or older tick.
  bool announce(const ClockTick& tick);
  /// From the acknowledging thread: the newest tick to acknowledge, waiting at most
  /// `timeout_s`; nullopt when there is none new.
  std::optional<int64_t> wait_ack(double timeout_s);
  /// The released tick's number (0 before the first).
  int64_t released_tick() const { return released_tick_.load(std::memory_order_acquire); }
  /// Ticks released before their inputs had all arrived (consume_timeout_s ran out).
  int64_t late_releases() const { return late_releases_.load(std::memory_order_relaxed); }
  bool started() const { return released_tick() > 0; }

 private:
  void ack(int64_t tick);

  LockstepConfig config_;
  common::SteadyClock wall_;
  std::atomic<int64_t> released_ns_{0};
  std::atomic<int64_t> released_tick_{0};
  std::atomic<int64_t> next_deadline_ns_{0};
  std::atomic<int64_t> announced_tick_{0};
  std::atomic<int64_t> announced_ns_{0};
  std::atomic<int64_t> announced_totals_[2] = {0, 0};
  std::atomic<int64_t> consumed_[2] = {0, 0};
  std::atomic<int64_t> acked_{0};
  std::atomic<int64_t> ack_wanted_{0};
  std::atomic<int64_t> late_releases_{0};
  std::atomic<bool> resend_{false};
  // Futex words (32-bit): bumped on every change the waiters care about.
  std::atomic<int32_t> release_seq_{0};
  std::atomic<int32_t> announce_seq_{0};
  std::atomic<int32_t> consume_seq_{0};
  std::atomic<int32_t> ack_seq_{0};
};

}  // namespace orchard::firmware
