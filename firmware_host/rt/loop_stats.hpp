#pragma once
/// Fixed-bin latency histograms (1 us bins up to 20 ms, then an overflow bin): constant
/// memory, no allocation after construction, percentile queries.

#include <algorithm>
#include <array>
#include <cstdint>

namespace orchard::firmware {

class LatencyHistogram {
 public:
  static constexpr int kBins = 20000;  ///< 1 us each

  void add_ns(int64_t ns) noexcept {
    const int64_t us = std::max<int64_t>(0, ns / 1000);
    ++bins_[static_cast<std::size_t>(std::min<int64_t>(us, kBins))];
    ++count_;
    max_ns_ = std::max(max_ns_, ns);
  }
  void reset() noexcept {
    bins_.fill(0);
    count_ = 0;
    max_ns_ = 0;
  }
  int64_t count() const noexcept { return count_; }
  double max_us() const noexcept { return static_cast<double>(max_ns_) * 1e-3; }
  /// The q-quantile (0..1) [us], bin resolution; the max for the overflow bin.
  double percentile_us(double q) const noexcept {
    if (count_ == 0) return 0.0;
    const int64_t rank = std::max<int64_t>(1, static_cast<int64_t>(q * static_cast<double>(count_) + 0.999999));
    int64_t seen = 0;
    for (int i = 0; i <= kBins; ++i) {
      seen += bins_[static_cast<std::size_t>(i)];
      if (seen >= rank) return i == kBins ? max_us() : static_cast<double>(i);
    }
    return max_us();
  }

 private:
  std::array<int64_t, kBins + 1> bins_{};
  int64_t count_ = 0;
  int64_t max_ns_ = 0;
};

/// Summary published in CONTROLLER_STATUS.
struct LoopStatsSummary {
  int64_t cycles = 0;
  int64_t overruns = 0;
  double rate_hz = 0.0;
  double jitter_p50_us = 0.0, jitter_p99_us = 0.0, jitter_max_us = 0.0;
  double compute_p50_us = 0.0, compute_p99_us = 0.0, compute_max_us = 0.0;
};

}  // namespace orchard::firmware
