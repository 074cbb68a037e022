#pragma once
/// Voxel-grid downsampling (centroid per voxel), hash based: no extent limits.

#include "mapping/core/types.hpp"

namespace orchard::mapping {

/// One centroid per occupied `voxel_m` cube; voxel_m <= 0 returns the input.
PointCloud voxel_downsample(const PointCloud& points, double voxel_m);

/// Applies T to every point.
PointCloud transform_points(const PointCloud& points, const Eigen::Isometry3d& T);

}  // namespace orchard::mapping
