#pragma once
/// The LCM side of orchard-controller: PATH and CONTROL_REQUEST in (into the loop's triple
/// buffer and request ring), telemetry out (GNSS_FIX, ROBOT_POSE, DRIVE_CMD, TRACKING per
/// cycle; CHASSIS_STATE per feedback update; CONTROLLER_STATUS at the status rate).

#include <lcm/lcm-cpp.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/path_t.hpp>

#include <atomic>
#include <functional>
#include <string>

#include "firmware_host/app/lcm_convert.hpp"
#include "firmware_host/rt/control_loop.hpp"

namespace orchard::firmware {

struct BridgeConfig {
  double status_rate_hz = 4.0;
  common::PathLimits path_limits;
  /// Clocks for utime stamps and the status period (nullptr: wall and monotonic); the
  /// lockstep clock in simulation. Must outlive the bridge.
  const common::Clock* wall = nullptr;
  const common::Clock* mono = nullptr;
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

 private:
  void on_path(const lcm::ReceiveBuffer*, const std::string&, const orchard::path_t* msg);
  void on_request(const lcm::ReceiveBuffer*, const std::string&,
                  const orchard::control_request_t* msg);
  ClockPair clocks() const;

  lcm::LCM& lcm_;
  ControlLoop& loop_;
  BridgeConfig config_;
  CountersFn counters_;
  std::function<void(const std::string&)> log_;
  uint64_t chassis_version_ = 0;
  common::WallClock default_wall_;
  common::SteadyClock default_mono_;
  const common::Clock& wall_;
  const common::Clock& mono_;
};

}  // namespace orchard::firmware
