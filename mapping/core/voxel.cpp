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

VoxelCentroids::VoxelCentroids(double voxel_m)
    : inv_voxel_(1.0 / voxel_m), keys_(1024, kEmpty), at_(1024, 0) {
  if (!(voxel_m > 0.0) || !std::isfinite(voxel_m)) {
    throw std::invalid_argument("VoxelCentroids: voxel_m must be finite and > 0");
  }
}

void VoxelCentroids::grow() {
  std::vector<std::uint64_t> keys(keys_.size() * 2, kEmpty);
  std::vector<std::uint32_t> at(keys.size(), 0);
  const std::size_t mask = keys.size() - 1;
  for (std::size_t s = 0; s < keys_.size(); ++s) {
    if (keys_[s] == kEmpty) continue;
    std::size_t t = mix(keys_[s]) & mask;
    while (keys[t] != kEmpty) t = (t + 1) & mask;
    keys[t] = keys_[s];
    at[t] = at_[s];
  }
  keys_ = std::move(keys);
  at_ = std::move(at);
}

void VoxelCentroids::add_point(const Eigen::Vector3f& p) {
  if (!p.allFinite()) return;
  const std::uint64_t key = (axis_key(p.x(), inv_voxel_) << 42) |
                            (axis_key(p.y(), inv_voxel_) << 21) | axis_key(p.z(), inv_voxel_);
  const std::size_t mask = keys_.size() - 1;
  std::size_t s = mix(key) & mask;
  while (keys_[s] != kEmpty) {
    if (keys_[s] == key) {
      Voxel& v = voxel(at_[s]);
      v.sum += p.cast<double>();
      ++v.n;
      return;
    }
    s = (s + 1) & mask;
  }
  if (size_ >= 0xFFFFFFFFu) throw std::length_error("VoxelCentroids: over 2^32 voxels");
  const auto i = static_cast<std::uint32_t>(size_);
  if ((i >> kBlockBits) == blocks_.size()) {
    blocks_.emplace_back(new Voxel[std::size_t{1} << kBlockBits]);  // default-initialised: not zeroed
  }
  voxel(i) = {p.cast<double>(), 1};
  ++size_;
  keys_[s] = key;
  at_[s] = i;
  if (2 * size_ > keys_.size()) grow();
}

void VoxelCentroids::add(const PointCloud& points, const Eigen::Isometry3d& T) {
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f t = T.translation().cast<float>();
  const bool identity = T.matrix() == Eigen::Matrix4d::Identity();
  for (const Eigen::Vector3f& p : points) add_point(identity ? p : Eigen::Vector3f(R * p + t));
}

std::size_t VoxelCentroids::bytes() const {
  return blocks_.size() * (sizeof(Voxel) << kBlockBits) +
         keys_.capacity() * (sizeof(std::uint64_t) + sizeof(std::uint32_t));
}

PointCloud VoxelCentroids::take() {
  PointCloud out;
  out.reserve(size_);
  for (std::uint32_t i = 0; i < size_; ++i) {
    const Voxel& v = voxel(i);
    out.push_back((v.sum / static_cast<double>(v.n)).cast<float>());
  }
  blocks_.clear();
  blocks_.shrink_to_fit();
  size_ = 0;
  keys_ = std::vector<std::uint64_t>(1024, kEmpty);  // a fresh index: assign keeps the capacity
  at_ = std::vector<std::uint32_t>(1024, 0);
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
