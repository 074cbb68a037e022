#pragma once
/// Lock-free hand-offs between the real-time loop and other threads: a seqlock for "latest
/// value" data (GNSS fix, chassis feedback), a single-producer single-consumer ring for event
/// streams (telemetry out, requests in), and a triple buffer for the path snapshot.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <type_traits>

namespace orchard::firmware {

/// One writer, any number of readers; T trivially copyable. Readers never block the writer;
/// try_read() returns nullopt if it raced a write (retry next cycle or loop).
template <class T>
class Seqlock {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  void write(const T& value) noexcept {
    const uint64_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    copy_in(value);
    seq_.store(s + 2, std::memory_order_release);
  }
  /// A consistent copy, or nullopt when a write was in progress (or nothing written yet).
  std::optional<T> try_read() const noexcept {
    const uint64_t s1 = seq_.load(std::memory_order_acquire);
    if (s1 == 0 || (s1 & 1U) != 0) return std::nullopt;
    T out = copy_out();
    std::atomic_thread_fence(std::memory_order_acquire);
    if (seq_.load(std::memory_order_relaxed) != s1) return std::nullopt;
    return out;
  }
  /// Retries a few times; for non-RT readers and RT readers alike (bounded).
  std::optional<T> read(int attempts = 8) const noexcept {
    for (int i = 0; i < attempts; ++i) {
      if (auto v = try_read()) return v;
    }
    return std::nullopt;
  }
  uint64_t version() const noexcept { return seq_.load(std::memory_order_acquire) / 2; }

 private:
  // Word-wise relaxed atomic copies keep the racy read free of undefined behaviour.
  static constexpr std::size_t kWords = (sizeof(T) + sizeof(uint64_t) - 1) / sizeof(uint64_t);
  void copy_in(const T& v) noexcept {
    std::array<uint64_t, kWords> tmp{};
    std::memcpy(tmp.data(), &v, sizeof(T));
    for (std::size_t i = 0; i < kWords; ++i) data_[i].store(tmp[i], std::memory_order_relaxed);
  }
  T copy_out() const noexcept {
    std::array<uint64_t, kWords> tmp{};
    for (std::size_t i = 0; i < kWords; ++i) tmp[i] = data_[i].load(std::memory_order_relaxed);
    T out;
    std::memcpy(static_cast<void*>(&out), tmp.data(), sizeof(T));
    return out;
  }
  std::atomic<uint64_t> seq_{0};
  std::array<std::atomic<uint64_t>, kWords> data_{};
};

/// Bounded single-producer single-consumer ring. try_push fails (and counts) when full.
template <class T, std::size_t N>
class SpscRing {
  static_assert((N & (N - 1)) == 0, "N must be a power of two");

 public:
  bool try_push(const T& v) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == N) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[head & (N - 1)] = v;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }
  std::optional<T> try_pop() noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return std::nullopt;
    T v = slots_[tail & (N - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return v;
  }
  int64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  std::array<T, N> slots_{};
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
  std::atomic<int64_t> dropped_{0};
};

/// Triple buffer: the writer fills the back slot and publishes it; the reader takes the
/// newest published slot by an atomic exchange. Neither ever waits. T is preallocated by the
/// caller (e.g. a Path with reserved capacity) so publishing does not allocate in the reader.
template <class T>
class TripleBuffer {
 public:
  TripleBuffer() = default;
  /// Writer: the slot to fill before publish().
  T& back() noexcept { return slots_[back_]; }
  /// Writer: makes back() the newest value.
  void publish() noexcept {
    back_ = static_cast<int>(middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex);
  }
  /// Reader: switches to the newest value if one was published since; returns whether it did.
  bool update() noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    front_ = static_cast<int>(middle_.exchange(front_, std::memory_order_acq_rel) & kIndex);
    return true;
  }
  /// Reader: the current value.
  const T& front() const noexcept { return slots_[front_]; }
  /// Access to every slot at set-up (reserve storage).
  std::array<T, 3>& slots() { return slots_; }

 private:
  static constexpr int kFresh = 4;
  static constexpr int kIndex = 3;
  std::array<T, 3> slots_{};
  int back_ = 0;
  std::atomic<int> middle_{1};
  int front_ = 2;
};

}  // namespace orchard::firmware
