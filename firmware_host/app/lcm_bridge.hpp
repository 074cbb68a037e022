#pragma once
/// The LCM side of orchard-controller: PATH_CHUNK (assembled here, outside the loop thread),
/// PATH (short paths in one message) and CONTROL_REQUEST in, every packet validated by
/// lcm_adapt before use and counted per channel when refused; the finished path goes to the
/// loop through its triple buffer. Out: PATH_REQUEST for missing chunks, telemetry (GNSS_FIX,
/// ROBOT_POSE, DRIVE_CMD, TRACKING per cycle; CHASSIS_STATE per feedback update) and
/// CONTROLLER_STATUS at the status rate. Watches the commander's heartbeat when configured.
/// PATH, PATH_CHUNK and CONTROL_REQUEST must carry a valid signature (lcm_adapt/signing.hpp)
/// unless the bridge is insecure; refusals are counted per channel and per reason in status.

#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <functional>
#include <string>

#include "common/clock.hpp"
#include "firmware_host/app/lcm_convert.hpp"
#include "firmware_host/rt/control_loop.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "lcm_adapt/reject_counters.hpp"
#include "lcm_adapt/signing.hpp"

namespace orchard::firmware {

struct BridgeConfig {
  double status_rate_hz = 4.0;
  common::PathLimits path_limits;
  /// Clocks for utime stamps and the status period (nullptr: wall and monotonic); the
  /// lockstep clock in simulation. Must outlive the bridge.
  const common::Clock* wall = nullptr;
  const common::Clock* mono = nullptr;
  double resend_after_s = 0.2;        ///< ask for missing chunks after this long without one [s]
  double stall_timeout_s = 5.0;       ///< drop an incomplete path after this long [s]
  double commander_timeout_s = 0.0;   ///< stop when CONTROL_REQUESTs stop mid-path; 0 = off [s]
  int64_t log_every = 100;            ///< log the 1st rejection per channel, then 1 in N
  /// The controller's site datum: paths stating another are refused (nullopt: no check).
  std::optional<common::Datum> datum;
  /// Signatures of PATH, PATH_CHUNK and CONTROL_REQUEST.
  lcm_adapt::LinkSecurity security;
};

class LcmBridge {
 public:
  using CountersFn = std::function<StatusCounters()>;
  /// `log`: receives one human line per notable event (paths accepted/rejected, requests).
  LcmBridge(lcm::LCM& lcm, ControlLoop& loop, const BridgeConfig& config, CountersFn counters,
            std::function<void(const std::string&)> log);
  /// Thread body until `stop`; the final status is published on the way out.
  void run(const std::atomic<bool>& stop);
  /// Drains the telemetry ring and publishes (also used after the loop stops).
  void flush_telemetry();
  void publish_status();
  /// Resend requests, stalled assemblies and the commander heartbeat, at monotonic `now_ns`.
  void supervise(int64_t now_ns);

 private:
  void warn_unstated(int64_t path_id, const std::string& warning);
  void on_path(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_chunk(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_request(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void reject(const std::string& channel, const std::string& why);
  /// Verifies `m`'s signature (unless insecure); false (counted, logged) when refused.
  template <class Msg>
  bool authentic(const std::string& channel, Msg& m);
  void install(std::optional<common::Path> path, int64_t path_id, std::string error);
  /// Why START of `path_id` cannot be accepted now ("" when it can).
  std::string refuse_start(int64_t path_id) const;
  ClockPair clocks() const;

  lcm::LCM& lcm_;
  ControlLoop& loop_;
  BridgeConfig config_;
  lcm_adapt::Limits limits_;
  CountersFn counters_;
  std::function<void(const std::string&)> log_;
  uint64_t chassis_version_ = 0;
  common::WallClock default_wall_;
  common::SteadyClock default_mono_;
  const common::Clock& wall_;
  const common::Clock& mono_;
  lcm_adapt::RejectCounters rejects_;
  lcm_adapt::Verifier verifier_;
  std::string auth_last_reject_;
  lcm_adapt::PathAssembler assembler_;
  int64_t unstated_warned_path_id_ = -1;  ///< path id whose "datum not stated" was logged
  int64_t held_path_id_ = 0;          ///< last path handed to the loop
  int64_t last_request_sent_ns_ = 0;
  int64_t resend_requests_ = 0;
  std::string request_refused_;
  int64_t last_command_ns_ = -1;      ///< latest valid CONTROL_REQUEST (-1: none)
  bool commander_lost_ = false;
};

}  // namespace orchard::firmware
