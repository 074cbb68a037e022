#pragma once
/// Closed-loop re-simulation: the controller core (orchard::firmware::Controller, the library
/// orchard-controller links) with candidate gains drives the simulator's plant
/// (orchard::sim::VehiclePlant) configured with the identified delay, lag and slip, seeing the
/// robot through the simulator's RTK receiver model with the recorded noise, along the
/// recorded path. Scored with the Table 2 statistics (orchard::eval). Pure and deterministic
/// for a seed; one call is independent of any other, so candidates run in parallel.

#include <cstdint>
#include <functional>
#include <optional>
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

/// The gains a sweep varies. The pure-pursuit gains always; the tracking law, the LQR's
/// weights and the estimator's noise settings when set (unset: the controller config's).
struct GainSet {
  double lookahead_base_m = 1.0;        ///< Ld0 [m]
  double lookahead_gain_s = 1.0;        ///< Kv [s]
  double integral_gain = 0.5;           ///< Ki [rad/s per m s]
  double lateral_accel_max_mps2 = 0.5;  ///< speed regulation on curves [m/s^2]
  double lookahead_curvature_ratio = 0.5;  ///< Ld <= ratio / |kappa| (0 = the paper's law)
  std::optional<firmware::TrackingLaw> law;       ///< control_law
  std::optional<double> lqr_weight_lateral;       ///< lqr.weight_lateral [1/m^2]
  std::optional<double> lqr_weight_heading;       ///< lqr.weight_heading [1/rad^2]
  std::optional<double> lqr_weight_omega;         ///< lqr.weight_omega [1/(rad/s)^2]
  std::optional<double> lqr_weight_integral;      ///< lqr.weight_integral [1/(m s)^2]
  std::optional<double> estimator_yaw_noise_rad2pm;    ///< estimator.yaw_noise_rad2pm
  std::optional<double> estimator_lateral_noise_m2pm;  ///< estimator.lateral_noise_m2pm
};

/// The pure-pursuit part of a gain set (the rest unset).
inline GainSet pure_pursuit_gains(double ld0_m, double kv_s, double ki, double lat_accel_mps2,
                                  double curvature_ratio) {
  GainSet g;
  g.lookahead_base_m = ld0_m;
  g.lookahead_gain_s = kv_s;
  g.integral_gain = ki;
  g.lateral_accel_max_mps2 = lat_accel_mps2;
  g.lookahead_curvature_ratio = curvature_ratio;
  return g;
}

/// The estimator's measurement settings from the identification: RTK sigma, heading sigma
/// and latency from the recorded GNSS, the ICR expansion prior from the slip fit (each only
/// when identified).
firmware::StateEstimatorConfig estimator_for(const PlantIdentification& id,
                                             firmware::StateEstimatorConfig base);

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
  /// Everything but the swept gains. The paper's pure pursuit on the raw fix unless the run's
  /// controller.yaml (--controller-config) or the grid (sweep.control_law) says otherwise.
  firmware::ControllerConfig controller = firmware::paper_controller_config();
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
