#pragma once
/// Smoothness features (pipeline step 3): Eq. (1) over neighbours on the same row, 6 sectors per
/// row, edge and planar points, occluded and parallel-beam points rejected.

#include "mapping/core/segmentation.hpp"

#include <vector>

namespace orchard::mapping {

/// The kept (ground + cluster) returns of a range image, row by row, columns ascending.
struct OrderedCloud {
  PointCloud points;               ///< LiDAR frame [m]
  std::vector<int> row;
  std::vector<int> col;
  std::vector<float> range_m;
  std::vector<std::uint8_t> ground;
  std::vector<float> time_s;       ///< per point when the image has times, else empty [s]
  std::vector<int> row_start;      ///< first index of each row (size rows)
  std::vector<int> row_end;        ///< one past the last index of each row (size rows)
};

OrderedCloud make_ordered_cloud(const RangeImage& image, const Segmentation& seg);

struct FeatureConfig {
  int neighbours = 5;              ///< points each side in Eq. (1)
  int sectors = 6;                 ///< sub-images per row
  double edge_threshold = 0.005;   ///< c above this may be an edge (Eq. 1, unitless; a 90 deg
                                   ///< corner gives ~2 x column step in rad)
  double planar_threshold = 0.002; ///< c below this may be planar
  int sharp_per_sector = 2;        ///< strongest edges per sector (scan-to-scan source)
  int less_sharp_per_sector = 20;  ///< edges per sector kept as targets
  int flat_per_sector = 4;         ///< flattest planar points per sector
  double occlusion_gap_m = 0.3;    ///< range jump that marks the far side as occluded [m]
  double parallel_ratio = 0.02;    ///< |dr| > ratio*r on both sides: beam parallel to surface
  int max_column_gap = 10;         ///< neighbours further apart in columns do not count
  double less_flat_voxel_m = 0.2;  ///< less_flat downsampling (0 = keep all) [m]
};

struct FeatureSet {
  PointCloud sharp;                ///< strongest edge points [m]
  PointCloud less_sharp;           ///< all selected edge points (includes sharp) [m]
  PointCloud flat;                 ///< flattest planar points [m]
  PointCloud less_flat;            ///< every non-edge kept point (includes flat) [m]
};

/// Eq. (1): c_i = ||sum_{j in S, j != i} (p_j - p_i)|| / (|S| * ||p_i||), S = `neighbours` each
/// side on the same row. Points without a full neighbourhood get -1.
std::vector<float> smoothness(const OrderedCloud& cloud, int neighbours);

/// Edge / planar selection per row sector, with occluded and parallel-beam points rejected.
FeatureSet extract_features(const OrderedCloud& cloud, const FeatureConfig& cfg);

}  // namespace orchard::mapping
