#pragma once
/// A per-voxel point cap on the stored map (KISS-ICP's VoxelHashMap keeps at most
/// max_points_per_voxel points in a voxel): once a map voxel holds its cap, further points
/// falling in it are not stored. The store then grows with the area mapped, not with the drive
/// (a lane driven twice, a headland crossed every lane, a robot standing still add nothing).

#include "mapping/core/types.hpp"

#include <cstdint>
#include <unordered_map>

namespace orchard::mapping {

struct VoxelCapConfig {
  double voxel_m = 0.3;          ///< side of a capped map voxel [m]
  int max_points_per_voxel = 20; ///< points a map voxel may hold; 0: no cap
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// What admit() kept of one cloud.
struct VoxelCapResult {
  PointCloud kept_lidar;     ///< the admitted points, in the cloud's own (LiDAR) frame [m]
  int dropped = 0;           ///< points whose map voxel was full
};

class VoxelPointCap {
 public:
  explicit VoxelPointCap(VoxelCapConfig cfg = {});
  /// Admits the points of `points_lidar` (placed in the map by T_map_lidar) whose map voxel
  /// holds fewer than the cap, counting them; the rest are dropped. Order is kept.
  VoxelCapResult admit(const PointCloud& points_lidar, const Eigen::Isometry3d& T_map_lidar);
  /// Points admitted so far (never more than voxels() * max_points_per_voxel).
  std::int64_t points() const { return points_; }
  std::int64_t dropped() const { return dropped_; }
  std::size_t voxels() const { return counts_.size(); }
  /// Memory of the voxel counts themselves [MB] (approximate: nodes and buckets).
  double index_mb() const;
  const VoxelCapConfig& config() const { return cfg_; }

 private:
  VoxelCapConfig cfg_;
  std::unordered_map<std::uint64_t, std::uint16_t> counts_;
  std::int64_t points_ = 0, dropped_ = 0;
};

}  // namespace orchard::mapping
