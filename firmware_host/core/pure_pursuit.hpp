#pragma once
/// Pure pursuit with a speed-dependent look-ahead and an integral term on lateral error, the
/// tracking law of the paper: Ld = clamp(Ld0 + Kv |v|, Ld_min, Ld_max), kappa = 2 sin(alpha)/l,
/// omega = v kappa - Ki * integral(e dt).

#include <Eigen/Core>

#include "common/path.hpp"
#include "common/se2.hpp"
#include "firmware_host/core/path_progress.hpp"

namespace orchard::firmware {

struct PurePursuitConfig {
  double lookahead_base_m = 1.0;       ///< Ld0 (paper 1 m) [m]
  double lookahead_gain_s = 1.0;       ///< Kv (paper 1) [s]
  double lookahead_min_m = 0.5;        ///< [m]
  double lookahead_max_m = 4.0;        ///< [m]
  /// Regulated look-ahead: Ld <= ratio / |kappa| for the largest path curvature within Ld
  /// ahead, so the chord does not cut across a tight turn (0 disables) [-].
  double lookahead_curvature_ratio = 0.5;
  /// Ki (paper 0.5) [rad/s per m s on omega; 1/s as a look-ahead offset, see below].
  double integral_gain = 0.5;
  /// Where the integral acts. false (default, the paper's literal law): omega += -Ki * I; its
  /// linearised loop on a straight at speed v, s^3 + (2v/Ld) s^2 + (2v^2/Ld^2) s + v Ki, is
  /// stable only for Ki < 4 v^2 / Ld^3 (paper gains at 1 m/s: on the boundary), which the
  /// reset on crossings below keeps bounded. true: the look-ahead point is shifted sideways by
  /// Ki * I [m]; the loop s^3 + (2v/Ld) s^2 + (2v^2/Ld^2) s + 2 v^2 Ki / Ld^2 is stable for
  /// Ki < 2 v / Ld (margin 2 at the paper's gains), better without disturbances but a weaker
  /// low-frequency gain against terrain roughness (measured worse in the simulator, README).
  bool integral_on_lookahead = false;
  /// Empty the integral whenever the lateral error changes sign (a colleague's anti-overshoot
  /// rule). With the literal law it is what keeps the boundary-stable loop from weaving
  /// (measured: straight mean 0.013 m with it, 0.031 m without) [-].
  bool integral_reset_on_crossing = true;
  /// Leak of the integral: dI/dt = e - leak * I (0: pure integral) [1/s].
  double integral_leak_per_s = 0.0;
  double integral_limit_m_s = 0.2;     ///< anti-windup clamp on the integral [m s]
  double integral_band_m = 0.1;        ///< integrate only while |e| is below this [m]
  double projection_back_m = 1.0;      ///< search window behind the last projection [m]
  double projection_ahead_m = 3.0;     ///< and ahead of it [m]
};

/// One step's geometry and command.
struct PurePursuitResult {
  common::PathProjection projection;
  double lookahead_m = 0.0;          ///< Ld used [m]
  Eigen::Vector2d lookahead_point_m{0.0, 0.0};
  double alpha_rad = 0.0;            ///< look-ahead bearing in the base frame [rad]
  double curvature_radpm = 0.0;      ///< 2 sin(alpha) / l [1/m]
  double integral_m_s = 0.0;         ///< integral of lateral error after this step [m s]
  double omega_correction_radps = 0.0;  ///< -Ki * integral (integral on omega) [rad/s]
  double lookahead_offset_m = 0.0;   ///< Ki * integral (integral on the look-ahead) [m]
  double remaining_m = 0.0;          ///< path length left from the projection [m]
};

class PurePursuit {
 public:
  explicit PurePursuit(const PurePursuitConfig& config = {}) : config_(config) {}

  /// Forget the progress and the integral (new path). `s_hint_m`: where to search first.
  void reset(double s_hint_m = 0.0);
  /// Finds the projection over the whole path next time (after a large jump).
  void relocalise() { progress_.relocalise(); }

  /// One control step at speed `v_mps` (for the look-ahead) over `dt_s`. Path size >= 2.
  /// Allocation-free.
  PurePursuitResult step(const common::Path& path, const common::Se2& T_map_base, double v_mps,
                         double dt_s);

  /// The look-ahead distance for a speed [m].
  double lookahead_for(double v_mps) const;
  const PurePursuitConfig& config() const { return config_; }

 private:
  void update_integral(const common::PathProjection& projection, double dt_s);
  double regulate_lookahead(const common::Path& path, double s_m, double ld_m) const;
  PurePursuitConfig config_;
  PathProgress progress_;
  double integral_m_s_ = 0.0;
  common::SegmentKind last_kind_ = common::SegmentKind::kRow;
};

/// The point at arc length s along the path, continued straight along the final tangent
/// beyond the end (so the look-ahead stays Ld away while stopping) [m].
Eigen::Vector2d point_at_extended(const common::Path& path, double s_m);
/// The path heading at arc length s, the final one beyond the end [rad].
double yaw_at_extended(const common::Path& path, double s_m);

}  // namespace orchard::firmware
