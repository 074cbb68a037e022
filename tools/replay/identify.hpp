#pragma once
/// Plant identification from a recorded run: pure delay, acceleration limit and first-order
/// lag of speed and yaw rate from the commands (DRIVE_CMD) against the chassis's track motion
/// (CHASSIS_STATE), then the track slip (ICR expansion growing with turn rate, longitudinal
/// slip, sideslip) from the track motion against the ground motion (SIM_TRUTH, else GNSS_FIX),
/// and the GNSS noise. Output-error fits (simulate the model, compare with the measurement),
/// which measurement noise does not bias; quality as RMSE and R^2.

#include <string>

#include "tools/replay/run_log.hpp"
#include "tools/sim/vehicle_plant.hpp"

namespace orchard::replay {

struct IdentifyConfig {
  double resample_dt_s = 0.002;        ///< model simulation step [s]
  double max_delay_s = 0.5;            ///< delay search range [0, max] [s]
  double max_lag_s = 2.0;              ///< lag search range [0, max] [s]
  double max_rate_limit = 1000.0;      ///< upper bound of the fitted ramp limit [unit/s]
  double min_speed_mps = 0.2;          ///< slip fit uses samples moving at least this fast
  double max_align_offset_s = 0.1;     ///< time alignment search of track vs ground motion [s]
  double derivative_half_window_s = 0.1;  ///< smoothing of differentiated positions [s]
  int max_evaluations = 300;           ///< Nelder-Mead budget per fit
  bool shared_delay = true;            ///< one delay for speed and yaw rate (refit jointly)
};

/// One first-order-plus-delay fit y = gain * lag(ramp(delay(u))).
struct LagFit {
  bool ok = false;
  std::string message;             ///< why not ok, or the source of the measurement
  double delay_s = 0.0;
  double lag_s = 0.0;              ///< first-order time constant [s]
  double rate_limit = 0.0;         ///< ramp limit [unit/s] (at max_rate_limit: not active)
  double gain = 1.0;
  double rmse = 0.0;               ///< [unit of the signal]
  double r2 = 0.0;
  std::size_t samples = 0;
};

/// Track slip: v = (1 - s) v_track, omega = w_track / (a0 + a1 |w_track|), v_y = -k v omega.
struct SlipFit {
  bool ok = false;
  std::string message;
  std::string ground_source;       ///< "SIM_TRUTH" or "GNSS_FIX"
  double time_offset_s = 0.0;      ///< ground time minus track time that aligns them best
  double longitudinal_slip = 0.0;
  double icr_expansion_base = 1.0;
  double icr_expansion_per_radps = 0.0;
  double sideslip_gain_s = 0.0;
  double rmse_v_mps = 0.0, r2_v = 0.0;
  double rmse_omega_radps = 0.0, r2_omega = 0.0;
  std::size_t samples = 0;
};

/// What GNSS noise the re-simulation should reproduce.
struct GnssNoise {
  bool from_truth = false;         ///< residuals against SIM_TRUTH (else GST and smoothing)
  double rate_hz = 10.0;
  double sigma_position_m = 0.01;  ///< horizontal 1-sigma per axis [m]
  double sigma_heading_rad = 0.0035;
  double fixed_fraction = 1.0;     ///< epochs with RTK fixed (quality 4)
  double latency_s = 0.0;          ///< receive time minus epoch time (from truth only) [s]
  std::size_t epochs = 0;
};

struct PlantIdentification {
  LagFit speed;                    ///< DRIVE_CMD v -> CHASSIS_STATE v
  LagFit yaw_rate;                 ///< DRIVE_CMD omega -> CHASSIS_STATE omega
  SlipFit slip;
  GnssNoise gnss;
  bool ok() const { return speed.ok && yaw_rate.ok; }
};

/// Fits y(t) = gain * lag(ramp(u(t - delay))) to a measurement (output error, Nelder-Mead
/// from a coarse delay x lag grid). Pure; `u` is held between samples.
LagFit fit_first_order_delay(const std::vector<double>& u_t_s, const std::vector<double>& u,
                             const std::vector<double>& y_t_s, const std::vector<double>& y,
                             const IdentifyConfig& config);

/// Refits both channels with one pure delay (the plant has one), starting from the separate
/// fits: in closed-loop logs the speed command is mostly ramps, which cannot tell delay from
/// lag, while the yaw-rate command's corrections can. Leaves the fits as they are if either
/// is not ok.
void refit_shared_delay(const std::vector<double>& u_t_s, const std::vector<double>& v_cmd,
                        const std::vector<double>& omega_cmd, const std::vector<double>& y_t_s,
                        const std::vector<double>& v, const std::vector<double>& omega,
                        const IdentifyConfig& config, LagFit& speed, LagFit& yaw_rate);

/// Track slip from CHASSIS_STATE against SIM_TRUTH (else GNSS_FIX positions and heading),
/// after aligning the two by the time offset that fits best.
SlipFit fit_slip(const RunLog& run, const IdentifyConfig& config);

/// GNSS noise: residuals against SIM_TRUTH when present (lever arm fitted out), else the
/// receiver's GST sigmas and the second differences of the heading.
GnssNoise estimate_gnss_noise(const RunLog& run);

/// The whole identification of a run. Parts that lack their channels come back not ok with a
/// message naming what is missing.
PlantIdentification identify_plant(const RunLog& run, const IdentifyConfig& config = {});

/// A simulator plant configuration with the identified delay, lags, limits and slip filled in
/// over `base` (which supplies what the log cannot show: track width, speed limits, seed).
sim::VehiclePlantConfig to_plant_config(const PlantIdentification& id,
                                        sim::VehiclePlantConfig base);

}  // namespace orchard::replay
