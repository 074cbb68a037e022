#include "mapping/core/voxel_cap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <tuple>

namespace orchard::mapping {
namespace {

using Key = std::tuple<long, long, long>;

Key key_of(const Eigen::Vector3f& p, double v) {
  return {std::lround(std::floor(p.x() / v)), std::lround(std::floor(p.y() / v)),
          std::lround(std::floor(p.z() / v))};
}

Eigen::Isometry3d at(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 1.0);
  return T;
}

TEST(VoxelPointCap, KeepsTheFirstPointsOfEachVoxelUpToTheCap) {
  // A reference count kept beside the cap, in the map frame: a point is kept exactly when
  // its voxel held fewer than the cap before it.
  VoxelPointCap cap({0.5, 3});
  std::map<Key, int> count;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::uniform_real_distribution<double> pose(-1.0, 1.0);
  std::int64_t kept_total = 0;
  for (int k = 0; k < 30; ++k) {
    const Eigen::Isometry3d T = at(pose(rng), pose(rng), pose(rng));
    PointCloud pts;
    for (int i = 0; i < 200; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
    const VoxelCapResult r = cap.admit(pts, T);
    size_t j = 0;
    for (const auto& p : pts) {
      int& n = count[key_of((T.cast<float>() * p), 0.5)];
      if (n < 3) {
        ++n;
        ASSERT_LT(j, r.kept_lidar.size());
        EXPECT_TRUE(r.kept_lidar[j++].isApprox(p)) << k;  // same points, lidar frame, in order
      }
    }
    EXPECT_EQ(j, r.kept_lidar.size());
    EXPECT_EQ(static_cast<int>(pts.size() - r.kept_lidar.size()), r.dropped);
    kept_total += static_cast<std::int64_t>(r.kept_lidar.size());
  }
  EXPECT_EQ(cap.points(), kept_total);
  EXPECT_EQ(cap.voxels(), count.size());
  EXPECT_LE(cap.points(), static_cast<std::int64_t>(cap.voxels()) * 3);
  EXPECT_GT(cap.index_mb(), 0.0);
}

TEST(VoxelPointCap, TheStoreStopsGrowingWhenTheAreaIsCovered) {
  // The same 10 x 10 x 2 m block seen again and again: the points kept never exceed the
  // block's voxels times the cap, however many clouds come.
  VoxelPointCap cap({0.4, 5});
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> xy(0.0f, 10.0f), z(0.0f, 2.0f);
  const std::int64_t bound = 25 * 25 * 5 * 5;  // (10 / 0.4)^2 * (2 / 0.4) voxels * cap
  std::int64_t after_first = 0;
  for (int k = 0; k < 50; ++k) {
    PointCloud pts;
    for (int i = 0; i < 5000; ++i) pts.emplace_back(xy(rng), xy(rng), z(rng));
    cap.admit(pts, Eigen::Isometry3d::Identity());
    EXPECT_LE(cap.points(), bound) << k;
    if (k == 19) after_first = cap.points();
  }
  // Twenty clouds (100,000 points, ~32 per voxel) fill every voxel; thirty more add nothing.
  EXPECT_EQ(cap.points(), after_first);
  EXPECT_EQ(cap.points(), bound);
  EXPECT_EQ(cap.dropped(), 50 * 5000 - bound);
}

TEST(VoxelPointCap, ZeroCapKeepsEverythingAndConfigIsValidated) {
  VoxelPointCap cap({0.3, 0});
  PointCloud pts(100, Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(cap.admit(pts, Eigen::Isometry3d::Identity()).kept_lidar.size(), 100u);
  EXPECT_EQ(cap.points(), 100);
  EXPECT_THROW(VoxelPointCap({0.0, 20}), std::invalid_argument);
  EXPECT_THROW(VoxelPointCap({0.3, -1}), std::invalid_argument);
  EXPECT_THROW(VoxelPointCap({0.3, 70000}), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::mapping
