#include "mapping/core/voxel_cap.hpp"

#include <cmath>
#include <stdexcept>

namespace orchard::mapping {
namespace {

/// 21 bits per axis (+-1e6 voxels), as voxel_downsample.
std::uint64_t voxel_key(const Eigen::Vector3f& p, double inv) {
  auto axis = [&](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv)) +
                                      (1 << 20)) & 0x1FFFFF;
  };
  return (axis(p.x()) << 42) | (axis(p.y()) << 21) | axis(p.z());
}

}  // namespace

void VoxelCapConfig::validate() const {
  if (!(voxel_m > 0.0) || voxel_m > 100.0)
    throw std::invalid_argument("VoxelCapConfig.voxel_m: must be in (0, 100] m");
  if (max_points_per_voxel < 0 || max_points_per_voxel > 60000)
    throw std::invalid_argument("VoxelCapConfig.max_points_per_voxel: must be in [0, 60000]");
}

VoxelPointCap::VoxelPointCap(VoxelCapConfig cfg) : cfg_(cfg) { cfg_.validate(); }

VoxelCapResult VoxelPointCap::admit(const PointCloud& points_lidar,
                                    const Eigen::Isometry3d& T_map_lidar) {
  VoxelCapResult r;
  if (cfg_.max_points_per_voxel == 0) {
    r.kept_lidar = points_lidar;
    points_ += static_cast<std::int64_t>(points_lidar.size());
    return r;
  }
  const Eigen::Matrix3f R = T_map_lidar.linear().cast<float>();
  const Eigen::Vector3f t = T_map_lidar.translation().cast<float>();
  const double inv = 1.0 / cfg_.voxel_m;
  const auto cap = static_cast<std::uint16_t>(cfg_.max_points_per_voxel);
  r.kept_lidar.reserve(points_lidar.size());
  for (const auto& p : points_lidar) {
    const Eigen::Vector3f q = R * p + t;
    if (!q.allFinite()) {
      ++r.dropped;
      continue;
    }
    std::uint16_t& n = counts_[voxel_key(q, inv)];
    if (n >= cap) {
      ++r.dropped;
      continue;
    }
    ++n;
    r.kept_lidar.push_back(p);
  }
  r.kept_lidar.shrink_to_fit();
  points_ += static_cast<std::int64_t>(r.kept_lidar.size());
  dropped_ += r.dropped;
  return r;
}

double VoxelPointCap::index_mb() const {
  // libstdc++: one heap node per entry (next pointer, key, value, cached hash) + a bucket.
  const double node = sizeof(void*) + sizeof(std::uint64_t) + sizeof(std::uint64_t) +
                      sizeof(std::size_t);
  return (static_cast<double>(counts_.size()) * node +
          static_cast<double>(counts_.bucket_count()) * sizeof(void*)) /
         (1024.0 * 1024.0);
}

}  // namespace orchard::mapping
