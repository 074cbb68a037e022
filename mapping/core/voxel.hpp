#pragma once
/// Voxel-grid downsampling (centroid per voxel), hash based: no extent limits.

#include <cstdint>
#include <memory>
#include <vector>

#include "mapping/core/types.hpp"

namespace orchard::mapping {

/// Centroids of the points added so far, one per occupied `voxel_m` cube, in the order the
/// voxels were first met. Points come in cloud by cloud (each moved by its pose), so a map of
/// many keyframes is voxelised without first concatenating them: memory grows with the voxels
/// (about 60-90 bytes each: sum and count in blocks of 4096, and an open-addressing index of
/// key and position, 12 bytes a slot, kept at most half full), not with the points; growing
/// never copies the voxels. Non-finite points are passed over.
class VoxelCentroids {
 public:
  explicit VoxelCentroids(double voxel_m);  ///< voxel_m > 0
  /// Adds `T * p` for every p (the product in float, as transform_points).
  void add(const PointCloud& points, const Eigen::Isometry3d& T = Eigen::Isometry3d::Identity());
  std::size_t size() const { return size_; }
  /// Bytes held by the voxels and the index.
  std::size_t bytes() const;
  /// The centroids (first-seen order); the accumulator is empty afterwards.
  PointCloud take();

 private:
  struct Voxel {
    Eigen::Vector3d sum;
    std::uint32_t n;
  };
  static constexpr int kBlockBits = 12;  ///< 4096 voxels a block
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  ///< no key is all ones (63 bits)
  Voxel& voxel(std::uint32_t i) {
    return blocks_[i >> kBlockBits][i & ((1u << kBlockBits) - 1)];
  }
  void add_point(const Eigen::Vector3f& p);
  void grow();
  double inv_voxel_;
  std::size_t size_ = 0;
  std::vector<std::unique_ptr<Voxel[]>> blocks_;
  std::vector<std::uint64_t> keys_;  ///< the index: a voxel key per slot (kEmpty: free) ...
  std::vector<std::uint32_t> at_;    ///< ... and its voxel; size a power of two
};

/// One centroid per occupied `voxel_m` cube (first-seen order); voxel_m <= 0 returns the input.
PointCloud voxel_downsample(const PointCloud& points, double voxel_m);

/// Applies T to every point.
PointCloud transform_points(const PointCloud& points, const Eigen::Isometry3d& T);

}  // namespace orchard::mapping
