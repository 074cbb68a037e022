#pragma once
/// From a waypoint polyline to a sampled path: G2 cubic Bezier corners under |kappa| <= 1/R_min
/// (or the plain polyline with sharp corners), sampled at ds with analytic yaw and curvature.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "common/path.hpp"
#include "planner/core/bezier.hpp"
#include "planner/core/cost_map.hpp"

namespace orchard::planner {

/// A polyline vertex; `kind` is the kind of the segment that leaves it.
struct Waypoint {
  Eigen::Vector2d p_m{0.0, 0.0};
  common::SegmentKind kind = common::SegmentKind::kRow;
  bool fixed = false;  ///< polyline repair must keep this vertex where it is
};

struct SmoothingConfig {
  double r_min_m = 0.9;        ///< minimum turning radius [m]
  double ds_m = 0.05;          ///< sample spacing [m]
  double corner_slack = 1.0;   ///< tangent length as a multiple of the minimum (>= 1)
  double max_sharpness_radpm2 = 4.0;  ///< |dkappa/ds| bound (0: none) [1/m^2]
};

/// A straight line or a cubic Bezier piece of the path.
struct Primitive {
  bool is_curve = false;
  Eigen::Vector2d a_m{0.0, 0.0}, b_m{0.0, 0.0};  ///< line end points
  CubicBezier curve;                              ///< when is_curve
  common::SegmentKind kind = common::SegmentKind::kRow;
  double length_m = 0.0;
};

struct SmoothResult {
  bool ok = false;
  std::string reason;  ///< why the polyline cannot be smoothed within the limits
  std::vector<Primitive> primitives;
  /// Corners left sharp (CornerFallback::kSharp): a reversal, or a corner whose segments are
  /// too short for its G2 curve. The path stops there and leaves in the new direction.
  std::vector<Eigen::Vector2d> sharp_corners_m;
};

/// What smooth_polyline does with a corner it cannot take within R_min.
enum class CornerFallback {
  kFail,   ///< the whole result fails with the corner in the reason (local checks use this)
  kSharp,  ///< that corner alone stays a sharp polyline vertex; the rest is smoothed
};

/// Drops repeated vertices (the last one's outgoing kind is kept) and collinear vertices
/// between segments of the same kind (never a fixed one).
std::vector<Waypoint> simplify_polyline(const std::vector<Waypoint>& polyline);

/// Replaces every corner by a G2 corner of minimal tangent length for 1/R_min. A corner that
/// reverses direction, or where two corners need more straight than there is, fails the
/// result (kFail, with the corner's position in the reason) or stays sharp (kSharp: of two
/// corners sharing a too-short segment, the one needing the longer tangent; listed in
/// sharp_corners_m). Curvature stays within 1/R_min on every smoothed corner either way.
SmoothResult smooth_polyline(const std::vector<Waypoint>& polyline, const SmoothingConfig& config,
                             CornerFallback fallback = CornerFallback::kFail);

/// The polyline as straight primitives with sharp corners (the paper's plain comb path).
SmoothResult sharp_polyline(const std::vector<Waypoint>& polyline);

/// Samples the primitives every ds (plus the exact end) with s, x, y, yaw, curvature and kind;
/// speed is left 0 for the speed profile.
std::vector<common::PathSample> sample_primitives(const std::vector<Primitive>& primitives,
                                                  double ds_m);

/// Index of the first sample whose footprint touches an obstacle, or nullopt.
std::optional<std::size_t> first_collision(const CostMap& map,
                                           const std::vector<common::PathSample>& samples);

/// Minimal G2 tangent length for a deflection under the config's limits (1e9 for reversals).
double corner_tangent_m(double deflection_rad, const SmoothingConfig& config);

/// Kind that wins when two segment kinds meet at a corner (headland turn > transit > row).
common::SegmentKind stronger_kind(common::SegmentKind a, common::SegmentKind b);

}  // namespace orchard::planner
