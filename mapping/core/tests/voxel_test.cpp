#include "mapping/core/voxel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace orchard::mapping {
namespace {

using Key = std::tuple<long, long, long>;

/// A reference written apart from the implementation: an ordered map from the voxel's integer
/// coordinates (floor(x / v)) to the sum and count, with the first-seen order kept beside it.
struct Reference {
  double voxel_m;
  std::map<Key, std::pair<Eigen::Vector3d, int>> cells;
  std::vector<Key> order;
  void add(const Eigen::Vector3f& p) {
    if (!p.allFinite()) return;
    const Key k{std::lround(std::floor(p.x() / voxel_m)), std::lround(std::floor(p.y() / voxel_m)),
                std::lround(std::floor(p.z() / voxel_m))};
    auto [it, inserted] = cells.try_emplace(k, Eigen::Vector3d::Zero(), 0);
    if (inserted) order.push_back(k);
    it->second.first += p.cast<double>();
    ++it->second.second;
  }
  PointCloud centroids() const {
    PointCloud out;
    for (const Key& k : order) {
      const auto& [sum, n] = cells.at(k);
      out.push_back((sum / n).cast<float>());
    }
    return out;
  }
};

Eigen::Isometry3d at(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 1.0);
  return T;
}

PointCloud random_cloud(std::mt19937& rng, int n, float half_extent_m) {
  std::uniform_real_distribution<float> u(-half_extent_m, half_extent_m);
  PointCloud c;
  for (int i = 0; i < n; ++i) c.emplace_back(u(rng), u(rng), 0.2f * u(rng));
  return c;
}

TEST(VoxelCentroids, CloudByCloudEqualsTheReferenceOverTheConcatenation) {
  // Several posed clouds that overlap (the same area seen from keyframes around it), enough
  // voxels to make the index grow many times (1024 slots at the start).
  std::mt19937 rng(7);
  const double voxel_m = 0.1;
  VoxelCentroids acc(voxel_m);
  Reference ref{voxel_m, {}, {}};
  PointCloud concatenated;
  for (int k = 0; k < 12; ++k) {
    const PointCloud c = random_cloud(rng, 20000, 6.0f);
    const Eigen::Isometry3d T = at(0.7 * k, -0.3 * k, 0.2 * k);
    acc.add(c, T);
    for (const Eigen::Vector3f& p : transform_points(c, T)) {
      ref.add(p);
      concatenated.push_back(p);
    }
  }
  ASSERT_GT(ref.order.size(), 50000u);
  EXPECT_EQ(acc.size(), ref.order.size());
  EXPECT_GT(acc.bytes(), acc.size() * 40);
  const PointCloud got = acc.take();
  const PointCloud want = ref.centroids();
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_LT((got[i] - want[i]).norm(), 1e-6f) << "centroid " << i;
  }
  // The one-cloud form is the same accumulator.
  EXPECT_EQ(voxel_downsample(concatenated, voxel_m), got);
  EXPECT_EQ(acc.size(), 0u);  // taken, and its memory with it: as small as a new one
  EXPECT_EQ(acc.bytes(), VoxelCentroids(voxel_m).bytes());
}

TEST(VoxelCentroids, CentroidsLieInTheirVoxelAndNonFinitePointsArePassedOver) {
  const double voxel_m = 0.5;
  VoxelCentroids acc(voxel_m);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  acc.add({{0.1f, 0.1f, 0.1f}, {0.3f, 0.2f, 0.4f}, {nan, 0.f, 0.f}, {0.f, inf, 0.f},
           {-0.1f, 0.1f, 0.1f}, {0.6f, 0.1f, 0.1f}});
  const PointCloud c = acc.take();
  ASSERT_EQ(c.size(), 3u);  // [0, 0.5), [-0.5, 0) and [0.5, 1) along x
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector3f(0.2f, 0.15f, 0.25f)));
  EXPECT_TRUE(c[1].isApprox(Eigen::Vector3f(-0.1f, 0.1f, 0.1f)));
  EXPECT_TRUE(c[2].isApprox(Eigen::Vector3f(0.6f, 0.1f, 0.1f)));
  EXPECT_TRUE(acc.take().empty());
}

TEST(VoxelCentroids, RefusesAVoxelSideThatIsNotPositive) {
  EXPECT_THROW(VoxelCentroids(0.0), std::invalid_argument);
  EXPECT_THROW(VoxelCentroids(-0.1), std::invalid_argument);
  EXPECT_THROW(VoxelCentroids(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  const PointCloud c{{1.f, 2.f, 3.f}, {1.01f, 2.f, 3.f}};
  EXPECT_EQ(voxel_downsample(c, 0.0), c);  // the one-cloud form: <= 0 keeps every point
}

}  // namespace
}  // namespace orchard::mapping
