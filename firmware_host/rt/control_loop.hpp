#pragma once
/// The hard loop: one thread waking on absolute CLOCK_MONOTONIC deadlines. Per cycle it reads
/// the latest GNSS fix and chassis feedback (seqlocks), the e-stop line, the current path
/// snapshot (triple buffer) and at most one operator request (ring), runs the controller core,
/// writes one CAN command frame and pushes a telemetry record (ring). No allocation, no
/// blocking lock, no exceptions, no logging in cycle().

#include <atomic>
#include <cstdint>

#include "common/clock.hpp"
#include "common/path.hpp"
#include "firmware_host/core/controller.hpp"
#include "firmware_host/drivers/can_transport.hpp"
#include "firmware_host/drivers/chassis.hpp"
#include "firmware_host/drivers/estop.hpp"
#include "firmware_host/drivers/gnss_fix.hpp"
#include "firmware_host/rt/handoff.hpp"
#include "firmware_host/rt/loop_clock.hpp"
#include "firmware_host/rt/loop_stats.hpp"

namespace orchard::firmware {

struct LoopConfig {
  double rate_hz = 50.0;           ///< control rate (10..500) [Hz]
  int rt_priority = 80;            ///< SCHED_FIFO priority where permitted
  int cpu = -1;                    ///< CPU to pin the loop to (-1: none)
  bool lock_memory = true;         ///< mlockall where permitted
  double estop_debounce_s = 0.02;  ///< [s]
  double shutdown_timeout_s = 1.0; ///< wait for the chassis to report stopped [s]
  double stopped_speed_mps = 0.02; ///< "stopped" threshold on the chassis feedback [m/s]
  double period_s() const { return 1.0 / rate_hz; }
};

/// The path the loop follows, written by a non-RT thread into a preallocated slot.
struct PathSnapshot {
  common::Path path;
  int64_t path_id = 0;
  bool valid = false;
  bool present = false;
};

struct RequestMsg {
  Request request = Request::kNone;
  int64_t path_id = 0;
};

/// What the loop did in one cycle, for the publisher thread.
struct TelemetryRecord {
  int64_t cycle = 0;
  int64_t mono_ns = 0;
  int64_t wall_utime_us = 0;
  ControllerOutput out;
  bool gnss_present = false;
  GnssFix gnss;
  bool gnss_new = false;        ///< the fix changed since the previous cycle
  ChassisFeedback chassis;
  CanWriteStatus can_status = CanWriteStatus::kOk;
};

/// Summary shared with the status publisher (seqlock).
struct LoopStatus {
  LoopStatsSummary stats;
  ControllerState state = ControllerState::kIdle;
  FaultReason fault = FaultReason::kNone;
  int64_t path_id = 0;
  bool estop_active = false;
  int64_t telemetry_dropped = 0;
};

class ControlLoop {
 public:
  /// `clock`: the loop's clock source (nullptr: CLOCK_MONOTONIC, the robot's); it must outlive
  /// the loop.
  ControlLoop(const LoopConfig& loop, const ControllerConfig& controller, CanTransport& can,
              const ChassisProtocol& protocol, EstopInput& estop, const common::Clock& wall,
              LoopClock* clock = nullptr);

  Seqlock<GnssFix>& gnss() { return gnss_; }
  Seqlock<ChassisFeedback>& chassis() { return chassis_; }
  TripleBuffer<PathSnapshot>& paths() { return paths_; }
  SpscRing<RequestMsg, 64>& requests() { return requests_; }
  SpscRing<TelemetryRecord, 512>& telemetry() { return telemetry_; }
  const Seqlock<LoopStatus>& status() const { return status_; }

  /// One cycle at monotonic time `now_ns`, having woken `wake_latency_ns` after its deadline.
  /// `shutting_down` commands zero whatever the controller says. Real-time safe.
  void cycle(int64_t now_ns, int64_t wake_latency_ns, bool shutting_down = false);

  /// Runs at the configured rate until `stop` is set, then commands zero until the chassis
  /// reports stopped or shutdown_timeout_s passes. A clock that stalls faults the controller
  /// ("clock stalled"), commands zero and ends the run. Call from the thread set up for RT.
  void run(const std::atomic<bool>& stop);
  /// True once run() has returned (after a stop request or a stalled clock).
  bool ended() const { return ended_.load(std::memory_order_acquire); }
  LoopClock& clock() { return clock_; }

  const LoopConfig& config() const { return loop_; }
  int64_t cycles() const { return cycle_count_; }

 private:
  void publish_status() noexcept;

  LoopConfig loop_;
  Controller controller_;
  CanTransport& can_;
  const ChassisProtocol& protocol_;
  DebouncedEstop estop_;
  const common::Clock& wall_;
  MonotonicLoopClock monotonic_;
  LoopClock& clock_;
  bool clock_stalled_ = false;
  std::atomic<bool> ended_{false};

  Seqlock<GnssFix> gnss_;
  Seqlock<ChassisFeedback> chassis_;
  TripleBuffer<PathSnapshot> paths_;
  SpscRing<RequestMsg, 64> requests_;
  SpscRing<TelemetryRecord, 512> telemetry_;
  Seqlock<LoopStatus> status_;

  GnssFix last_gnss_{};
  bool have_gnss_ = false;
  int64_t last_gnss_seq_ = -1;
  ChassisFeedback last_chassis_{};
  int can_failures_ = 0;
  int64_t cycle_count_ = 0;
  int64_t overruns_ = 0;
  bool estop_active_ = false;
  ControllerOutput last_out_{};
  LatencyHistogram jitter_;
  LatencyHistogram compute_;
  int64_t cycle_start_ns_ = 0;
  int64_t run_start_ns_ = 0;
};

}  // namespace orchard::firmware
