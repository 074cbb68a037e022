#pragma once
/// The controller core run in-process against the simulated robot, on simulated time: the
/// same data path as the two processes (NMEA bytes through the controller's parser and fix
/// builder, AgileX frames through its codec), without threads or sockets, so it is fast and
/// exactly repeatable. Used for the paper's experiment and for closed-loop re-simulation.

#include <cstdint>
#include <string>
#include <vector>

#include "common/path.hpp"
#include "firmware_host/core/controller.hpp"
#include "tools/eval/tracking_stats.hpp"
#include "tools/sim/sim_config.hpp"

namespace orchard::sim {

struct ClosedLoopConfig {
  SimConfig sim{};                         ///< the simulated robot (its events included)
  firmware::ControllerConfig controller{};
  double control_rate_hz = 10.0;           ///< controller cycle rate [Hz]
  double start_after_s = 1.0;              ///< CMD_START this long after t = 0 [s]
  double timeout_s = 300.0;                ///< give up after this much simulated time [s]
  double settle_after_finish_s = 1.0;      ///< keep simulating after FINISHED [s]
  double truth_rate_hz = 50.0;             ///< trajectory sampling [Hz]
  /// Record the controller's state estimate beside the plant's truth at this rate (0: off),
  /// for the estimator's consistency tests [Hz].
  double estimate_rate_hz = 0.0;
};

/// The controller's estimate and the plant's truth at one control cycle.
struct EstimateSample {
  double t_s = 0.0;
  common::Se2 truth{};               ///< true T_map_base
  double truth_v_mps = 0.0;
  double truth_omega_radps = 0.0;
  firmware::StateEstimate estimate{};
  firmware::ControllerState state = firmware::ControllerState::kIdle;
  firmware::FaultReason fault = firmware::FaultReason::kNone;
};

struct StateChange {
  double t_s = 0.0;
  firmware::ControllerState state = firmware::ControllerState::kIdle;
  firmware::FaultReason fault = firmware::FaultReason::kNone;
};

struct ClosedLoopResult {
  std::vector<eval::TrajectorySample> truth;  ///< true base pose and speed
  std::vector<StateChange> states;            ///< every controller state change
  std::vector<EstimateSample> estimates;      ///< when estimate_rate_hz > 0
  firmware::EstimatorCounters estimator;      ///< the estimator's counters at the end
  firmware::ControllerState final_state = firmware::ControllerState::kIdle;
  double end_t_s = 0.0;
  double finish_t_s = -1.0;                   ///< first FINISHED [s]; -1 never
  int64_t control_cycles = 0;
  int64_t nmea_bad = 0;                       ///< sentences the controller's parser rejected
  double max_abs_omega_cmd_radps = 0.0;
  bool timed_out = false;
};

/// Runs until FINISHED (plus settling), a latched ESTOP/FAULT with the robot stopped for
/// settle_after_finish_s, or the timeout.
ClosedLoopResult run_closed_loop(const ClosedLoopConfig& config, const common::Path& path);

/// The controller's antenna geometry matching the simulated receiver's lever arms.
firmware::AntennaConfig antenna_for(const RtkReceiverConfig& rtk);

}  // namespace orchard::sim
