#include "mapping/core/voxel.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace orchard::mapping {

PointCloud voxel_downsample(const PointCloud& points, double voxel_m) {
  if (voxel_m <= 0.0 || points.empty()) return points;
  struct Acc {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
  };
  const double inv = 1.0 / voxel_m;
  std::unordered_map<std::uint64_t, Acc> cells;
  cells.reserve(points.size() / 2 + 1);
  std::vector<std::uint64_t> order;  // keeps the output deterministic (first-seen order)
  order.reserve(points.size() / 2 + 1);
  for (const auto& p : points) {
    if (!p.allFinite()) continue;
    // 21 bits per axis: +-1e6 voxels, i.e. +-100 km at 0.1 m.
    auto key = [&](float v) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inv)) +
                                        (1 << 20)) & 0x1FFFFF;
    };
    const std::uint64_t k = (key(p.x()) << 42) | (key(p.y()) << 21) | key(p.z());
    auto [it, inserted] = cells.try_emplace(k);
    if (inserted) order.push_back(k);
    it->second.sum += p.cast<double>();
    ++it->second.n;
  }
  PointCloud out;
  out.reserve(order.size());
  for (auto k : order) {
    const Acc& a = cells[k];
    out.push_back((a.sum / a.n).cast<float>());
  }
  return out;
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
