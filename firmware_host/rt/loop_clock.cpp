#include "firmware_host/rt/loop_clock.hpp"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <climits>

namespace orchard::firmware {
namespace {

static_assert(sizeof(std::atomic<int32_t>) == sizeof(int32_t) && std::atomic<int32_t>::is_always_lock_free,
              "futex words must be plain 32-bit integers");

constexpr int64_t kMaxWaitNs = 100'000'000;  // re-check the watchdog at least this often

// Sleeps while `word` still holds `seen`, at most timeout_ns (spurious returns are fine).
void futex_wait(std::atomic<int32_t>& word, int32_t seen, int64_t timeout_ns) {
  const int64_t ns = std::clamp<int64_t>(timeout_ns, 1, kMaxWaitNs);
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  syscall(SYS_futex, reinterpret_cast<int32_t*>(&word), FUTEX_WAIT_PRIVATE, seen, &ts, nullptr, 0);
}

void futex_bump(std::atomic<int32_t>& word) {
  word.fetch_add(1, std::memory_order_acq_rel);
  syscall(SYS_futex, reinterpret_cast<int32_t*>(&word), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr, nullptr, 0);
}

int64_t seconds_to_ns(double s) { return static_cast<int64_t>(s * 1e9); }

void store_max(std::atomic<int64_t>& a, int64_t v) {
  int64_t cur = a.load(std::memory_order_acquire);
  while (v > cur && !a.compare_exchange_weak(cur, v, std::memory_order_acq_rel)) {
  }
}

}  // namespace

WaitResult MonotonicLoopClock::sleep_until(int64_t deadline_ns) {
  const timespec ts{static_cast<time_t>(deadline_ns / 1'000'000'000), static_cast<long>(deadline_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
  return WaitResult::kReached;
}

LockstepClock::LockstepClock(const LockstepConfig& config) : config_(config) {}

WaitResult LockstepClock::wait_start() {
  const int64_t end = wall_.now_ns() + seconds_to_ns(config_.start_timeout_s);
  while (!started()) {
    const int32_t seq = release_seq_.load(std::memory_order_acquire);
    if (started()) break;
    const int64_t left = end - wall_.now_ns();
    if (left <= 0) return WaitResult::kStalled;
    futex_wait(release_seq_, seq, left);
  }
  return WaitResult::kReached;
}

WaitResult LockstepClock::sleep_until(int64_t deadline_ns) {
  const int64_t stall_ns = seconds_to_ns(config_.stall_timeout_s);
  int64_t last_tick = released_tick();
  int64_t last_change = wall_.now_ns();
  while (true) {
    const int32_t seq = release_seq_.load(std::memory_order_acquire);
    if (now_ns() >= deadline_ns) return WaitResult::kReached;
    const int64_t wall = wall_.now_ns();
    if (released_tick() != last_tick) {
      last_tick = released_tick();
      last_change = wall;
    }
    const int64_t left = stall_ns - (wall - last_change);
    if (left <= 0) return WaitResult::kStalled;
    futex_wait(release_seq_, seq, left);
  }
}

void LockstepClock::ack(int64_t tick) {
  if (tick <= 0) return;
  const int64_t before = ack_wanted_.load(std::memory_order_acquire);
  store_max(ack_wanted_, tick);
  if (tick > before) futex_bump(ack_seq_);
}

void LockstepClock::cycle_done(int64_t next_deadline_ns) {
  next_deadline_ns_.store(next_deadline_ns, std::memory_order_release);
  ack(released_tick());
}

int64_t LockstepClock::receipt_ns(InputStream stream, int64_t total) {
  const auto s = static_cast<int>(stream);
  const int64_t end = wall_.now_ns() + seconds_to_ns(config_.consume_timeout_s);
  while (announced_totals_[s].load(std::memory_order_acquire) < total) {
    const int32_t seq = announce_seq_.load(std::memory_order_acquire);
    if (announced_totals_[s].load(std::memory_order_acquire) >= total) break;
    const int64_t left = end - wall_.now_ns();
    if (left <= 0) break;  // data without a tick (the simulator is not in lockstep): best effort
    futex_wait(announce_seq_, seq, left);
  }
  return std::max(announced_ns_.load(std::memory_order_acquire), now_ns());
}

void LockstepClock::consumed(InputStream stream, int64_t total) {
  store_max(consumed_[static_cast<int>(stream)], total);
  futex_bump(consume_seq_);
}

bool LockstepClock::announce(const ClockTick& tick) {
  if (tick.tick <= announced_tick_.load(std::memory_order_acquire)) {
    // The simulator repeats a tick when our acknowledgement was lost: send it again.
    if (tick.tick == released_tick() && ack_wanted_.load(std::memory_order_acquire) >= tick.tick) {
      resend_.store(true, std::memory_order_release);
      futex_bump(ack_seq_);
    }
    return false;
  }
  announced_totals_[0].store(tick.serial_bytes, std::memory_order_release);
  announced_totals_[1].store(tick.can_frames, std::memory_order_release);
  announced_ns_.store(tick.t_ns, std::memory_order_release);
  announced_tick_.store(tick.tick, std::memory_order_release);
  futex_bump(announce_seq_);
  // Release only once the input threads hold everything the simulator wrote up to this tick.
  const int64_t end = wall_.now_ns() + seconds_to_ns(config_.consume_timeout_s);
  auto delivered = [&] {
    return consumed_[0].load(std::memory_order_acquire) >= tick.serial_bytes &&
           consumed_[1].load(std::memory_order_acquire) >= tick.can_frames;
  };
  while (!delivered()) {
    const int32_t seq = consume_seq_.load(std::memory_order_acquire);
    if (delivered()) break;
    const int64_t left = end - wall_.now_ns();
    if (left <= 0) {
      late_releases_.fetch_add(1, std::memory_order_relaxed);
      break;
    }
    futex_wait(consume_seq_, seq, left);
  }
  released_ns_.store(tick.t_ns, std::memory_order_release);
  released_tick_.store(tick.tick, std::memory_order_release);
  futex_bump(release_seq_);
  // No cycle due at this tick: acknowledge at once (else the loop does after its cycle).
  const int64_t next = next_deadline_ns_.load(std::memory_order_acquire);
  if (next > tick.t_ns) ack(tick.tick);
  return true;
}

std::optional<int64_t> LockstepClock::wait_ack(double timeout_s) {
  auto take = [&]() -> std::optional<int64_t> {
    const int64_t want = ack_wanted_.load(std::memory_order_acquire);
    const bool resend = resend_.exchange(false, std::memory_order_acq_rel);
    if (want > acked_.load(std::memory_order_acquire) || (resend && want > 0)) {
      acked_.store(want, std::memory_order_release);
      return want;
    }
    return std::nullopt;
  };
  const int32_t seq = ack_seq_.load(std::memory_order_acquire);
  if (auto a = take()) return a;
  futex_wait(ack_seq_, seq, seconds_to_ns(timeout_s));
  return take();
}

}  // namespace orchard::firmware
