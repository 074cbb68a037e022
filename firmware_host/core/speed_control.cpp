#include "firmware_host/core/speed_control.hpp"

#include <algorithm>
#include <cmath>

namespace orchard::firmware {

double SpeedController::target(const common::Path& path, double s_m, double curvature_cmd_radpm,
                               double heading_error_rad, double remaining_m) const {
  const common::PathSample here = path.at(s_m);
  double v = std::min(here.speed_mps, config_.max_speed_mps);

  // Largest curvature between here and the preview distance (path samples), and commanded.
  double kappa = std::abs(curvature_cmd_radpm);
  const std::size_t first = path.index_at(s_m);
  const std::size_t last = path.index_at(s_m + config_.curvature_preview_m) + 1;
  for (std::size_t i = first; i <= last && i < path.size(); ++i) {
    kappa = std::max(kappa, std::abs(path[i].curvature_radpm));
  }
  const double floor = std::min(config_.min_speed_mps, v);
  if (kappa > 1e-9) v = std::min(v, std::max(floor, std::sqrt(config_.lateral_accel_max_mps2 / kappa)));

  const double h = std::min(std::abs(heading_error_rad), config_.heading_slowdown_rad);
  v = std::min(v, std::max(floor, v * (1.0 - h / config_.heading_slowdown_rad)));

  // v^2 = 2 a d: arrive at the end at zero.
  v = std::min(v, std::sqrt(2.0 * config_.end_decel_mps2 * std::max(0.0, remaining_m)));
  return std::max(0.0, v);
}

SpeedCommand SpeedController::command(double target_mps, double curvature_radpm,
                                      double omega_correction_radps, double v_prev_mps,
                                      double dt_s) const {
  SpeedCommand c;
  c.target_mps = target_mps;
  double v = std::clamp(target_mps, v_prev_mps - config_.decel_mps2 * dt_s,
                        v_prev_mps + config_.accel_mps2 * dt_s);
  v = std::clamp(v, 0.0, config_.max_speed_mps);
  double omega = v * curvature_radpm + omega_correction_radps;
  if (std::abs(omega) > config_.max_omega_radps) {
    // Keep the curvature: slow down rather than leave the circle.
    const double k = std::abs(curvature_radpm);
    if (k > 1e-9) v = std::min(v, config_.max_omega_radps / k);
    omega = std::clamp(v * curvature_radpm + omega_correction_radps, -config_.max_omega_radps,
                       config_.max_omega_radps);
  }
  c.v_mps = v;
  c.omega_radps = omega;
  return c;
}

SpeedCommand SpeedController::stop_step(double v_prev_mps, double omega_prev_radps,
                                        double dt_s) const {
  SpeedCommand c;
  const double v_abs = std::abs(v_prev_mps);
  const double v_new = std::max(0.0, v_abs - config_.stop_decel_mps2 * dt_s);
  if (v_new < 0.02) return c;  // below the chassis' resolution: zero
  const double scale = v_abs > 1e-9 ? v_new / v_abs : 0.0;
  c.v_mps = std::copysign(v_new, v_prev_mps);
  c.omega_radps = omega_prev_radps * scale;
  return c;
}

}  // namespace orchard::firmware
