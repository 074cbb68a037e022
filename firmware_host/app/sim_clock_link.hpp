#pragma once
/// The controller's end of lockstep simulated time: subscribes SIM_CLOCK and feeds the
/// LockstepClock, and acknowledges each tick on SIM_CLOCK_ACK when the loop is done with it.
/// Only `orchard-controller --sim-clock` builds one, and only on a URL that cannot leave the
/// host (sim_clock_refusal): the robot always runs on CLOCK_MONOTONIC.

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "firmware_host/rt/loop_clock.hpp"

namespace orchard::firmware {

/// Why the simulated clock may not be used on `lcm_url` (nullopt: allowed). Allowed only for
/// LCM traffic that stays on this host: udpm with ttl=0, or memq://.
std::optional<std::string> sim_clock_refusal(const std::string& lcm_url);

class SimClockLink {
 public:
  /// `can_frames_tx` reports the CAN frames sent so far (carried in every acknowledgement).
  SimClockLink(const std::string& lcm_url, LockstepClock& clock,
               std::function<int64_t()> can_frames_tx);
  ~SimClockLink();
  SimClockLink(const SimClockLink&) = delete;
  SimClockLink& operator=(const SimClockLink&) = delete;

  /// Starts the subscriber and acknowledging threads.
  void start();
  /// Stops and joins them.
  void stop();
  int64_t ticks_received() const { return ticks_.load(std::memory_order_relaxed); }
  int64_t decode_errors() const { return bad_.load(std::memory_order_relaxed); }

 private:
  void receive_loop();
  void ack_loop();

  lcm::LCM lcm_;
  LockstepClock& clock_;
  std::function<int64_t()> can_frames_tx_;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> ticks_{0}, bad_{0};
  std::atomic<int64_t> tick_utime_[2] = {0, 0};  // tick number -> utime of the newest tick
  std::thread rx_, tx_;
};

}  // namespace orchard::firmware
