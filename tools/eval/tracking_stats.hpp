#pragma once
/// Table 2 statistics: the lateral deviation of the driven (true) trajectory from the path,
/// per segment kind (straight row, headland U-turn, transit) and overall: mean and max of
/// |lateral deviation|, heading error and time. A pure function; the log reading and
/// printing live in orchard-eval.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/path.hpp"

namespace orchard::eval {

/// One pose of the driven trajectory with its velocity (SIM_TRUTH, ROBOT_POSE, the
/// re-simulated plant): what the evaluation and the replay both work on.
struct TrajectorySample {
  double t_s = 0.0;
  double x_m = 0.0;     ///< map frame [m]
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double v_mps = 0.0;   ///< forward speed [m/s] (stationary samples can be skipped)
  double omega_radps = 0.0;  ///< yaw rate [rad/s] (0 where the source does not give it)
};

struct TrackingStatsConfig {
  /// Samples slower than this are left out (standing before the start or after the end) [m/s].
  double min_speed_mps = 0.05;
  /// Progress-tracking projection window behind / ahead of the last arc length [m]; keeps a
  /// sample from jumping to the other leg of a U-turn.
  double search_back_m = 1.0;
  double search_ahead_m = 3.0;
  /// The window ahead also grows by this much per metre driven since the previous sample, so
  /// a gap in the trajectory (messages the recorder lost while a whole-field path flooded the
  /// bus) does not leave the window behind the robot: projected onto the window's end, the
  /// along-path gap was counted as lateral error (3.55 m on the paper's plot).
  double search_ahead_per_driven_m = 2.0;
  /// Leave out samples that project onto the path's first or last point from outside
  /// (before the start line or beyond the end).
  bool skip_beyond_ends = true;
};

struct SegmentStats {
  std::size_t samples = 0;
  double mean_abs_lateral_m = 0.0;
  double max_abs_lateral_m = 0.0;
  double rms_lateral_m = 0.0;
  double mean_abs_heading_rad = 0.0;
  double max_abs_heading_rad = 0.0;
  double time_s = 0.0;       ///< time spent on this kind of segment [s]
  double distance_m = 0.0;   ///< driven distance on it [m]
};

/// Per-sample evaluation, for plots.
struct EvalPoint {
  double t_s = 0.0;
  double s_m = 0.0;               ///< arc length of the projection [m]
  double lateral_m = 0.0;         ///< signed, left positive [m]
  double heading_error_rad = 0.0;
  common::SegmentKind kind = common::SegmentKind::kRow;
};

struct TrackingStats {
  bool ok = false;
  std::string message;           ///< why not ok, or a one-line summary
  SegmentStats row, turn, transit, overall;
  std::vector<EvalPoint> points;
  double progress_m = 0.0;       ///< furthest arc length reached [m]
  double path_length_m = 0.0;
  double end_distance_m = 0.0;   ///< final position to the path's last point [m]

  const SegmentStats& of(common::SegmentKind kind) const;
};

/// Evaluates a trajectory (time-ordered) against a path (>= 2 samples).
TrackingStats evaluate_tracking(const common::Path& path,
                                std::span<const TrajectorySample> trajectory,
                                const TrackingStatsConfig& config = {});

}  // namespace orchard::eval
