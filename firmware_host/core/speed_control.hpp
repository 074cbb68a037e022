#pragma once
/// Speed target along the path: the path's speed profile, limited by curvature
/// (v <= sqrt(a_lat / |kappa|)), by heading error, by the distance left (stop at the end), and
/// by acceleration/deceleration and chassis limits.

#include "common/path.hpp"

namespace orchard::firmware {

struct SpeedControlConfig {
  double max_speed_mps = 1.5;          ///< chassis limit [m/s]
  double max_omega_radps = 1.0;        ///< chassis yaw-rate limit [rad/s]
  double accel_mps2 = 0.5;             ///< [m/s^2]
  double decel_mps2 = 1.0;             ///< normal slowing [m/s^2]
  double stop_decel_mps2 = 1.5;        ///< controlled stop (pause, fault) [m/s^2]
  double lateral_accel_max_mps2 = 0.5; ///< [m/s^2]
  double curvature_preview_m = 2.0;    ///< look this far ahead for curvature [m]
  double heading_slowdown_rad = 0.8;   ///< speed falls linearly to min at this heading error [rad]
  double min_speed_mps = 0.1;          ///< floor of the curvature/heading limits [m/s]
  double end_decel_mps2 = 0.5;         ///< braking towards the path end [m/s^2]
};

struct SpeedCommand {
  double v_mps = 0.0;
  double omega_radps = 0.0;
  double target_mps = 0.0;  ///< before the acceleration limits
};

class SpeedController {
 public:
  explicit SpeedController(const SpeedControlConfig& config = {}) : config_(config) {}

  /// The speed target at arc length s (no rate limits). Allocation-free.
  double target(const common::Path& path, double s_m, double curvature_cmd_radpm,
                double heading_error_rad, double remaining_m) const;

  /// Rate-limits `target` from the previous command and applies chassis limits; omega follows
  /// v * curvature + correction, and v is reduced when omega would exceed its limit.
  SpeedCommand command(double target_mps, double curvature_radpm, double omega_correction_radps,
                       double v_prev_mps, double dt_s) const;

  /// One step of a controlled stop from (v_prev, omega_prev): decelerate at stop_decel keeping
  /// the curvature, zero once below a small speed.
  SpeedCommand stop_step(double v_prev_mps, double omega_prev_mps, double dt_s) const;

  const SpeedControlConfig& config() const { return config_; }

 private:
  SpeedControlConfig config_;
};

}  // namespace orchard::firmware
