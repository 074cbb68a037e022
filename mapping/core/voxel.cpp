#include "mapping/core/voxel.hpp"

#include <cmath>
#include <stdexcept>

namespace orchard::mapping {

namespace {

/// 21 bits per axis: +-1e6 voxels, i.e. +-100 km at 0.1 m.
std::uint64_t axis_key(float v, double inv) {
  return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv)) + (1 << 20)) &
         0x1FFFFF;
}

/// A 64-bit mix (splitmix64's finaliser): neighbouring voxel keys land in distant slots.
std::uint64_t mix(std::uint64_t k) {
  k ^= k >> 30;
  k *= 0xbf58476d1ce4e5b9ULL;
  k ^= k >> 27;
  k *= 0x94d049bb133111ebULL;
  return k ^ (k >> 31);
}

}  // namespace

VoxelCentroids::VoxelCentroids(double voxel_m) : inv_voxel_(1.0 / voxel_m), slots_(1024, 0) {
  if (!(voxel_m > 0.0) || !std::isfinite(voxel_m)) {
    throw std::invalid_argument("VoxelCentroids: voxel_m must be finite and > 0");
  }
}

void VoxelCentroids::grow() {
  std::vector<std::uint32_t> bigger(slots_.size() * 2, 0);
  const std::size_t mask = bigger.size() - 1;
  for (std::size_t i = 0; i < voxels_.size(); ++i) {
    std::size_t s = mix(voxels_[i].key) & mask;
    while (bigger[s] != 0) s = (s + 1) & mask;
    bigger[s] = static_cast<std::uint32_t>(i + 1);
  }
  slots_ = std::move(bigger);
}

void VoxelCentroids::add_point(const Eigen::Vector3f& p) {
  if (!p.allFinite()) return;
  const std::uint64_t key = (axis_key(p.x(), inv_voxel_) << 42) |
                            (axis_key(p.y(), inv_voxel_) << 21) | axis_key(p.z(), inv_voxel_);
  const std::size_t mask = slots_.size() - 1;
  std::size_t s = mix(key) & mask;
  while (slots_[s] != 0) {
    Voxel& v = voxels_[slots_[s] - 1];
    if (v.key == key) {
      v.sum += p.cast<double>();
      ++v.n;
      return;
    }
    s = (s + 1) & mask;
  }
  if (voxels_.size() >= 0xFFFFFFFEu) throw std::length_error("VoxelCentroids: over 2^32 voxels");
  voxels_.push_back({key, p.cast<double>(), 1});
  slots_[s] = static_cast<std::uint32_t>(voxels_.size());
  if (2 * voxels_.size() > slots_.size()) grow();
}

void VoxelCentroids::add(const PointCloud& points, const Eigen::Isometry3d& T) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const bool identity = T.matrix() == Eigen::Matrix4d::Identity();
  for (const Eigen::Vector3f& p : points) add_point(identity ? p : Eigen::Vector3f(R * p + t));
}

std::size_t VoxelCentroids::bytes() const {
  return voxels_.size() * sizeof(Voxel) + slots_.capacity() * sizeof(std::uint32_t);
}

PointCloud VoxelCentroids::take() {
  PointCloud out;
  out.reserve(voxels_.size());
  for (const Voxel& v : voxels_) out.push_back((v.sum / static_cast<double>(v.n)).cast<float>());
  voxels_ = {};
  slots_.assign(1024, 0);
  return out;
}

PointCloud voxel_downsample(const PointCloud& points, double voxel_m) {
  if (voxel_m <= 0.0 || points.empty()) return points;
  VoxelCentroids v(voxel_m);
  v.add(points);
  return v.take();
}

PointCloud transform_points(const PointCloud& points, const Eigen::Isometry3d& T) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  PointCloud out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(R * p + t);
  return out;
}

}  // namespace orchard::mapping
