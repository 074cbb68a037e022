#pragma once
/// A lateral LQR on the path error with curvature feed-forward and gain scheduling by speed.
///
/// Linearised about the path (e lateral error, left positive; psi = yaw - path yaw;
/// dw = yaw rate minus the feed-forward v * kappa; I = integral of e):
///   I' = e,  e' = v psi,  psi' = dw,  dw' = (u - dw) / tau
/// where tau lumps the drive train's lag and pure delay (a first-order Pade view of the delay)
/// and u is the commanded yaw-rate correction: omega_cmd = v * kappa(s + v * preview) + u.
/// The discrete-time LQR gain u = -K(v) [I e psi dw]' is solved (Riccati iteration) at
/// construction for a table of speeds and interpolated per cycle. Allocation-free step().

#include <Eigen/Core>
#include <array>

#include "common/path.hpp"
#include "common/se2.hpp"
#include "firmware_host/core/pure_pursuit.hpp"

namespace orchard::firmware {

struct LateralLqrConfig {
  double period_s = 0.02;              ///< design period: the control cycle [s]
  double actuator_lag_s = 0.10;        ///< drive-train first-order lag [s]
  double actuator_delay_s = 0.04;      ///< pure delay from command to motion [s]
  double weight_integral = 400.0;      ///< Q on I [1/(m s)^2]
  double weight_lateral = 2500.0;      ///< Q on e [1/m^2]
  double weight_heading = 100.0;       ///< Q on psi [1/rad^2]
  double weight_omega = 25.0;          ///< R on u [1/(rad/s)^2]
  double schedule_min_speed_mps = 0.2; ///< gains below this speed are those at it [m/s]
  double schedule_max_speed_mps = 2.0; ///< [m/s]
  /// Feed-forward curvature taken this far ahead in time (the actuator's lag + delay) [s].
  double curvature_preview_s = 0.14;
  double integral_limit_m_s = 0.2;     ///< anti-windup clamp on I [m s]
  double integral_band_m = 0.1;        ///< integrate only while |e| is below this [m]
  double max_correction_radps = 0.6;   ///< |u| limit [rad/s]
  double projection_back_m = 1.0;      ///< search window behind the last projection [m]
  double projection_ahead_m = 3.0;     ///< and ahead of it [m]
};

/// Checks the ranges (positive period and weights, ...); throws std::invalid_argument naming
/// the field.
void validate(const LateralLqrConfig& config);

/// The gain at one speed: u = -(k_i I + k_e e + k_psi psi + k_w dw).
struct LqrGain {
  double k_integral = 0.0, k_lateral = 0.0, k_heading = 0.0, k_omega = 0.0;
};

/// The discrete LQR gain for speed v (solves the Riccati equation; not for the loop).
/// Throws std::runtime_error when the iteration does not converge.
LqrGain solve_lateral_lqr(const LateralLqrConfig& config, double v_mps);

class LateralLqr {
 public:
  static constexpr int kSchedule = 24;  ///< speeds in the gain table

  explicit LateralLqr(const LateralLqrConfig& config = {});

  void reset(double s_hint_m = 0.0);
  /// One control step. `omega_radps` is the yaw rate the chassis currently moves with (for the
  /// dw state). Returns the projection, the feed-forward curvature as `curvature_radpm` and
  /// the correction as `omega_correction_radps` (omega = v * curvature + correction).
  PurePursuitResult step(const common::Path& path, const common::Se2& T_map_base, double v_mps,
                         double omega_radps, double dt_s);
  /// The interpolated gain at a speed.
  LqrGain gain_for(double v_mps) const;
  const LateralLqrConfig& config() const { return config_; }

 private:
  LateralLqrConfig config_;
  std::array<LqrGain, kSchedule> table_{};
  PathProgress progress_;
  double integral_m_s_ = 0.0;
  common::SegmentKind last_kind_ = common::SegmentKind::kRow;
};

}  // namespace orchard::firmware
