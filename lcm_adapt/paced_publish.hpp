#pragma once
/// Publishing a run of chunk messages without overrunning a receiver's socket buffer: each
/// message is signed (when a Signer is given), encoded and published, and after every
/// `burst_chunks` messages the sender pauses `burst_pause_s`. The one loop PathSender and
/// GridSender share.

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "lcm_adapt/signing.hpp"

namespace orchard::lcm_adapt {

struct PacingConfig {
  int burst_chunks = 2;          ///< messages sent back to back ... (values < 1 count as 1)
  double burst_pause_s = 0.001;  ///< ... then this pause [s] (<= 0: none)
};

/// One pass of paced publication on one channel. Holds the burst count across publish() calls,
/// so a pass over scattered chunks (a resend) is paced like a whole send.
class PacedPublisher {
 public:
  /// `signer` may be nullptr (unsigned); `scratch` is reused for the encoded bytes.
  PacedPublisher(lcm::LCM& lcm, std::string channel, Signer* signer, const PacingConfig& pacing,
                 std::vector<unsigned char>& scratch)
      : lcm_(lcm), channel_(std::move(channel)), signer_(signer), pacing_(pacing),
        scratch_(scratch) {}

  /// Signs (re-stamps) `m`, publishes it and pauses at the end of a burst. Returns the bytes
  /// put on the wire.
  template <class Msg>
  std::size_t publish(Msg& m) {
    if (signer_ != nullptr) signer_->sign(channel_, m);
    scratch_.resize(static_cast<std::size_t>(m.getEncodedSize()));
    m.encode(scratch_.data(), 0, static_cast<int>(scratch_.size()));
    lcm_.publish(channel_, scratch_.data(), static_cast<unsigned int>(scratch_.size()));
    if (++in_burst_ >= std::max(1, pacing_.burst_chunks)) {
      in_burst_ = 0;
      if (pacing_.burst_pause_s > 0.0) {
        std::this_thread::sleep_for(std::chrono::duration<double>(pacing_.burst_pause_s));
      }
    }
    return scratch_.size();
  }

 private:
  lcm::LCM& lcm_;
  std::string channel_;
  Signer* signer_;
  PacingConfig pacing_;
  std::vector<unsigned char>& scratch_;
  int in_burst_ = 0;
};

}  // namespace orchard::lcm_adapt
