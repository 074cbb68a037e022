#pragma once
/// Tilt from the ground the robot has driven on (pipeline finish, with RTK): nothing in the
/// stack measures roll absolutely (RTK gives position and a dual-antenna heading, there is no
/// IMU), so over many lanes the LiDAR chain's roll drifts (1.4 deg over the paper plot's last
/// lanes). But every keyframe's base origin is a point of the ground whose height RTK pins to
/// centimetres, and a keyframe's scan sees the ground at the other keyframes' positions around
/// it (the lanes beside it, ahead and behind). The scan's ground heights there minus those
/// points' heights, fitted as a plane over the offsets, is the keyframe's tilt error: both
/// sides measure the same patches of ground, so the terrain's own slope and roughness cancel.
///
/// Pure core: Eigen and the standard library.

#include "mapping/core/types.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace orchard::mapping {

struct GroundTiltConfig {
  bool enabled = true;
  double cell_m = 0.5;            ///< ground height cells of a scan, base frame [m]
  double min_range_m = 2.0;       ///< ground points used from this far ... [m]
  double max_range_m = 15.0;      ///< ... to this far (horizontal, from the base origin) [m]
  int min_cell_points = 3;        ///< points a cell needs
  double cell_percentile = 0.2;   ///< a cell's ground: this low percentile of its heights
  double max_residual_m = 0.3;    ///< a sample further off the first fit is dropped [m]
  int min_samples = 12;           ///< ground points a tilt estimate needs
  double min_spread_m = 1.5;      ///< RMS spread of their offsets, along each base axis [m]
  double max_correction_rad = 0.1;  ///< a larger estimate is refused [rad]
  double sigma_rad = 0.0035;      ///< attitude factor 1-sigma, per tilt axis [rad]
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// A scan's ground heights around the robot: per cell of the base frame's xy plane, a low
/// percentile of the heights of the points in it (base frame) [m]. Sorted by key.
struct GroundSamples {
  double cell_m = 0.5;
  std::vector<std::pair<std::int32_t, float>> cells;
  /// Ground height at (x, y) in the base frame; false when the cell holds no ground.
  bool at(double x_m, double y_m, double* z_m) const;
};

/// The ground heights of `points_lidar` (a keyframe's scan) in the base frame.
GroundSamples sample_ground(const PointCloud& points_lidar, const Eigen::Isometry3d& T_base_lidar,
                            const GroundTiltConfig& cfg);

struct TiltEstimate {
  bool ok = false;
  /// Rotation about the base's x and y axes that levels the scan onto the ground points
  /// (T_map_base * Rot(delta) is the corrected pose) [rad].
  Eigen::Vector2d delta_rad = Eigen::Vector2d::Zero();
  int samples = 0;                ///< ground points used
  double rms_m = 0.0;             ///< residual after the fit [m]
  std::string why;                ///< when not ok
};

/// The tilt of the keyframe at `T_map_base` against `ground_map` (points of the ground in the
/// map frame: the base origins of the keyframes around it, RTK-pinned).
TiltEstimate estimate_tilt(const GroundSamples& own, const Eigen::Isometry3d& T_map_base,
                           const std::vector<Eigen::Vector3d>& ground_map,
                           const GroundTiltConfig& cfg);

}  // namespace orchard::mapping
