#pragma once
/// Ground segmentation and range-image clustering (pipeline step 2, LeGO-LOAM's filtering).

#include "mapping/core/range_image.hpp"

#include <cstdint>
#include <vector>

namespace orchard::mapping {

struct SegmentationConfig {
  /// Beams at or below this elevation may be ground (pairs of vertically adjacent rows) [rad].
  double ground_max_beam_altitude_rad = 0.0;
  double max_ground_slope_rad = 0.1745;      ///< inclination accepted as ground (10 deg) [rad]
  double sensor_mount_angle_rad = 0.0;       ///< pitch of the sensor on the robot [rad]
  /// Two neighbouring returns join one cluster when the angle beta (LeGO-LOAM) exceeds this [rad].
  double segment_angle_rad = 1.0472;         ///< 60 deg
  int min_cluster_points = 30;               ///< clusters at least this big are kept
  int min_cluster_points_multi_row = 5;      ///< ... or at least this big spanning
  int min_cluster_rows = 3;                  ///< ... at least this many rows (posts, trunks)
};

enum class PixelLabel : std::uint8_t { kEmpty = 0, kGround, kCluster, kDropped };

struct Segmentation {
  std::vector<PixelLabel> label;   ///< per pixel of the range image
  std::vector<int> cluster_id;     ///< per pixel, -1 for ground/empty
  int ground_pixels = 0;
  int clusters_kept = 0;
  int clusters_dropped = 0;
  int dropped_pixels = 0;          ///< pixels in dropped (small) clusters
};

/// Ground by inclination between vertically adjacent pixels, column by column: true = ground.
std::vector<std::uint8_t> segment_ground(const RangeImage& image, const SegmentationConfig& cfg);

/// Ground, then breadth-first clustering of the other returns; small clusters are dropped.
Segmentation segment(const RangeImage& image, const SegmentationConfig& cfg);

}  // namespace orchard::mapping
