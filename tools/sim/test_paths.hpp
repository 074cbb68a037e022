#pragma once
/// The paper's experiment (Fig. 16): two vineyard rows joined by a headland U-turn, as a
/// comb-type path (straight rows and a sharp rectangular turnaround, no smoothing) or as a
/// smooth, curvature-continuous (G2) path. Used until the planner's own paths are at hand;
/// any path file or PATH message can replace them.

#include "common/path.hpp"

namespace orchard::sim {

struct TwoRowConfig {
  double row_length_m = 20.0;   ///< length of each straight row [m]
  double row_spacing_m = 3.0;   ///< distance between the rows [m]
  double speed_mps = 1.0;       ///< target speed on every sample [m/s]
  double sample_step_m = 0.05;  ///< spacing of the samples [m]
  /// Comb path: how far past the row end the turnaround's straight connector lies [m].
  double comb_headland_m = 1.5;
  /// Smooth path: fraction of the turn's length spent in the two curvature ramps (0, 1];
  /// 1 = no constant-curvature arc.
  double smooth_ramp_fraction = 0.6;
  /// Smooth path speed profile: v <= sqrt(a_lat / |kappa|) in the turn, reached and left with
  /// at most `profile_accel_mps2` (as a planner's speed profile would); <= 0: constant speed.
  double turn_lateral_accel_mps2 = 0.0;
  double profile_accel_mps2 = 0.3;
  double start_x_m = 0.0;       ///< start of the first row (heading east) [m]
  double start_y_m = 0.0;
};

/// Row east, rectangular turnaround (two 90 deg corners), row west. Headland samples are
/// SegmentKind::kHeadlandTurn.
common::Path make_comb_path(const TwoRowConfig& config = {});

/// Row east, a G2 U-turn whose curvature rises and falls as raised-cosine ramps around a
/// constant arc, row west. Curvature and yaw are analytic.
common::Path make_smooth_path(const TwoRowConfig& config = {});

}  // namespace orchard::sim
