#pragma once
/// A tracked (skid-steer) vehicle plant: commanded (v, omega) -> pure delay -> limits ->
/// first-order lag -> track speeds -> instantaneous-centre-of-rotation (ICR) kinematics with
/// slip that grows with turn rate -> pose. Pure and deterministic for a given seed; advanced by
/// explicit steps, so it runs in real time (orchard-sim), faster than real time (experiments)
/// or in closed-loop re-simulation with identified parameters.

#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "common/se2.hpp"

namespace orchard::sim {

/// How a surface makes the tracks slip (ICR model, Martinez et al. 2005 style).
struct SurfaceConfig {
  std::string name = "grass";
  /// ICR expansion factor at zero turn rate: effective track spacing / nominal (>= 1).
  double icr_expansion_base = 1.05;
  /// Growth of the expansion factor per unit turn rate [1/(rad/s)].
  double icr_expansion_per_radps = 0.30;
  /// ICR longitudinal offset per unit forward speed, x_icr = k * v, so the body slides
  /// outwards in a turn: v_y = -x_icr * omega = -k * v * omega [s].
  double sideslip_gain_s = 0.02;
  /// Longitudinal track slip fraction at 1 m/s (actual speed = track speed * (1 - slip)).
  double longitudinal_slip = 0.01;
  /// Terrain roughness: 1-sigma yaw-rate disturbance at 1 m/s [rad/s] (0 = smooth).
  double roughness_yaw_rate_sigma_radps = 0.01;
  /// Terrain roughness: 1-sigma lateral velocity disturbance at 1 m/s [m/s].
  double roughness_lateral_sigma_mps = 0.005;
  /// Correlation time of the roughness disturbances (Gauss-Markov) [s].
  double roughness_correlation_s = 0.3;
};

/// Built-in surfaces: "concrete", "grass", "loose_soil", "ideal" (no slip, no roughness).
/// Throws std::invalid_argument for an unknown name.
SurfaceConfig surface_preset(const std::string& name);

struct VehiclePlantConfig {
  double track_width_m = 0.55;          ///< nominal distance between track centres [m]
  double max_speed_mps = 1.5;           ///< |v| limit of the chassis [m/s]
  double max_yaw_rate_radps = 2.0;      ///< |omega| limit [rad/s]
  double max_accel_mps2 = 1.0;          ///< |dv/dt| limit of the commanded speed [m/s^2]
  double max_yaw_accel_radps2 = 4.0;    ///< |domega/dt| limit [rad/s^2]
  double speed_lag_s = 0.10;            ///< first-order time constant of the track speed [s]
  double yaw_rate_lag_s = 0.10;         ///< first-order time constant of the yaw rate [s]
  double delay_s = 0.04;                ///< pure delay between command and actuation [s]
  SurfaceConfig surface{};
  uint64_t seed = 1;                    ///< roughness random generator seed
};

/// Checks ranges (positive widths and limits, non-negative lags, expansion >= 1);
/// throws std::invalid_argument naming the field.
void validate(const VehiclePlantConfig& config);

/// Everything the plant knows about itself at one instant.
struct PlantState {
  double t_s = 0.0;
  common::Se2 pose{};              ///< true T_map_base
  double v_mps = 0.0;              ///< true forward speed in base [m/s]
  double v_lateral_mps = 0.0;      ///< true sideways speed in base (left positive) [m/s]
  double omega_radps = 0.0;        ///< true yaw rate [rad/s]
  double track_left_mps = 0.0;     ///< left track surface speed (what encoders see) [m/s]
  double track_right_mps = 0.0;    ///< [m/s]
  double odom_left_m = 0.0;        ///< integrated left track distance [m]
  double odom_right_m = 0.0;       ///< [m]
  double cmd_v_mps = 0.0;          ///< command currently acting (after delay and limits)
  double cmd_omega_radps = 0.0;
};

class VehiclePlant {
 public:
  explicit VehiclePlant(const VehiclePlantConfig& config, const common::Se2& start = {});

  /// Sets the command the chassis's motor controller receives now (held until the next call).
  void command(double v_mps, double omega_radps);
  /// Advances the plant by dt (> 0) seconds. Large steps are split internally (<= 2 ms).
  void step(double dt_s);
  /// Forces the tracks to stop at once (mechanical brake, e.g. e-stop), clearing queued
  /// commands.
  void brake();

  const PlantState& state() const { return state_; }
  const VehiclePlantConfig& config() const { return config_; }
  /// Encoder view of the motion: speed and yaw rate from track speeds with the nominal width.
  double measured_v_mps() const;
  double measured_omega_radps() const;

 private:
  struct Timed {
    double t_s;
    double v_mps;
    double omega_radps;
  };
  void substep(double dt_s);
  Timed delayed_command() const;

  VehiclePlantConfig config_;
  PlantState state_;
  std::deque<Timed> queue_;
  double limited_v_mps_ = 0.0;      ///< after the acceleration limit
  double limited_omega_radps_ = 0.0;
  double lagged_v_mps_ = 0.0;       ///< after the first-order lag (track-level command)
  double lagged_omega_radps_ = 0.0;
  double rough_yaw_radps_ = 0.0;    ///< Gauss-Markov disturbance states
  double rough_lat_mps_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace orchard::sim
