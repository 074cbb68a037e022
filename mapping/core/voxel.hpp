#pragma once
/// Voxel-grid downsampling (centroid per voxel), hash based: no extent limits.

#include <cstdint>
#include <deque>
#include <vector>

#include "mapping/core/types.hpp"

namespace orchard::mapping {

/// Centroids of the points added so far, one per occupied `voxel_m` cube, in the order the
/// voxels were first met. Points come in cloud by cloud (each moved by its pose), so a map of
/// many keyframes is voxelised without first concatenating them: memory grows with the voxels
/// (about 48-56 bytes each: key, sum and count, and an open-addressing index of 4-byte
/// slots kept at most half full), not with the points. Non-finite points are passed over.
class VoxelCentroids {
 public:
  explicit VoxelCentroids(double voxel_m);  ///< voxel_m > 0
  /// Adds `T * p` for every p (the product in float, as transform_points).
  void add(const PointCloud& points, const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity());
  std::size_t size() const { return voxels_.size(); }
  /// Bytes held by the voxels and the index.
  std::size_t bytes() const;
  /// The centroids (first-seen order); the accumulator is empty afterwards.
  PointCloud take();

 private:
  struct Voxel {
    std::uint64_t key;
    Eigen::Vector3d sum;
    std::uint32_t n;
  };
  void add_point(const Eigen::Vector3f& p);
  void grow();
  double inv_voxel_;
  std::deque<Voxel> voxels_;  ///< a deque: growing never copies (nor doubles) the voxels
  std::vector<std::uint32_t> slots_;  ///< 1 + index into voxels_; 0 empty; size a power of two
};

/// One centroid per occupied `voxel_m` cube (first-seen order); voxel_m <= 0 returns the input.
PointCloud voxel_downsample(const PointCloud& points, double voxel_m);

/// Applies T to every point.
PointCloud transform_points(const PointCloud& points, const Eigen::Isometry3d& T);

}  // namespace orchard::mapping
