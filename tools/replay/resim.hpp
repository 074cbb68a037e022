#pragma once
/// Closed-loop re-simulation: the controller core (orchard::firmware::Controller, the library
/// orchard-controller links) with candidate gains drives the simulator's plant
/// (orchard::sim::VehiclePlant) configured with the identified delay, lag and slip, seeing the
/// robot through the simulator's RTK receiver model with the recorded noise, along the
/// recorded path. Scored with the Table 2 statistics (orchard::eval). Pure and deterministic
/// for a seed; one call is independent of any other, so candidates run in parallel.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/geodesy.hpp"
#include "common/path.hpp"
#include "common/se2.hpp"
#include "firmware_host/core/controller.hpp"
#include "tools/eval/tracking_stats.hpp"
#include "tools/replay/identify.hpp"
#include "tools/sim/rtk_receiver.hpp"
#include "tools/sim/vehicle_plant.hpp"

namespace orchard::replay {

/// The gains a sweep varies.
struct GainSet {
  double lookahead_base_m = 1.0;        ///< Ld0 [m]
  double lookahead_gain_s = 1.0;        ///< Kv [s]
  double integral_gain = 0.5;           ///< Ki [rad/s per m s]
  double lateral_accel_max_mps2 = 0.5;  ///< speed regulation on curves [m/s^2]
  double lookahead_curvature_ratio = 0.5;  ///< Ld <= ratio / |kappa| (0 = the paper's law)
};

/// The objective, stated: J = row_mean * mean|e|_row + row_max * max|e|_row
///   + turn_mean * mean|e|_turn + turn_max * max|e|_turn + time_per_s * T
///   + unfinished_m * (1 - progress / length)   (lateral deviations in metres, of the truth).
struct ObjectiveWeights {
  double row_mean = 1.0;
  double row_max = 1.0;
  double turn_mean = 1.0;
  double turn_max = 1.0;
  double time_per_s = 0.0;     ///< [1/s]
  double unfinished_m = 10.0;  ///< penalty for not reaching the end [m]
};

struct ResimConfig {
  firmware::ControllerConfig controller{};  ///< everything but the swept gains
  sim::VehiclePlantConfig plant{};          ///< identified plant (to_plant_config)
  sim::RtkReceiverConfig receiver{};        ///< identified noise (receiver_for)
  common::Datum datum{};
  double rate_hz = 50.0;                    ///< control rate of the recorded run [Hz]
  double chassis_feedback_hz = 50.0;        ///< chassis motion reports [Hz]
  double timeout_factor = 2.0;              ///< give up after factor * length / speed + 20 s
  int noise_seeds = 2;                      ///< noise realisations averaged per candidate
  uint64_t seed = 1;                        ///< first seed (same for every candidate)
  eval::TrackingStatsConfig stats{};
  ObjectiveWeights weights{};
};

struct ResimResult {
  bool finished = false;        ///< the controller reached FINISHED
  std::string end_state;        ///< final state (and fault)
  double time_s = 0.0;          ///< simulated time to the end [s]
  eval::TrackingStats stats;    ///< of the true trajectory
  double objective = 0.0;
  std::vector<eval::TrajectorySample> trajectory;  ///< true poses (when asked for)
};

/// What one control cycle of a re-simulation did (for recording it as a log).
struct ResimCycle {
  double t_s = 0.0;                            ///< cycle time [s]
  const firmware::ControllerOutput* output = nullptr;
  const sim::PlantState* plant = nullptr;      ///< after the cycle's step
  double chassis_v_mps = 0.0;                  ///< encoder view (track motion)
  double chassis_omega_radps = 0.0;
  const std::vector<sim::RtkEpoch>* epochs = nullptr;  ///< fixes delivered this cycle
};
using ResimObserver = std::function<void(const ResimCycle&)>;

/// Controller config with the gains of `g` put in.
firmware::ControllerConfig with_gains(firmware::ControllerConfig config, const GainSet& g);

/// Receiver config whose fixed-RTK noise, heading noise and rate match the recorded ones.
sim::RtkReceiverConfig receiver_for(const GnssNoise& noise, sim::RtkReceiverConfig base);

/// The objective of one run (see ObjectiveWeights).
double objective(const eval::TrackingStats& stats, bool finished, double time_s,
                 const ObjectiveWeights& weights);

/// One closed-loop run from `start` with noise seed `seed`.
ResimResult resimulate(const common::Path& path, const common::Se2& start, const GainSet& gains,
                       const ResimConfig& config, uint64_t seed, bool keep_trajectory = false,
                       const ResimObserver& observer = {});

/// The mean objective over config.noise_seeds runs (seeds seed, seed+1, ...), and the first
/// run's result.
ResimResult evaluate_gains(const common::Path& path, const common::Se2& start,
                           const GainSet& gains, const ResimConfig& config,
                           bool keep_trajectory = false);

}  // namespace orchard::replay
