#include "mapping/app/scan_store.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace orchard::mapping::app {
namespace {

/// Points one to each 5 cm voxel of a block (so the store's 5 cm filter keeps them all and a
/// 10 cm filter merges about eight into one), jittered inside their voxel.
PointCloud voxel_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.005, 0.005);
  PointCloud out;
  for (int i = 0; i < n; ++i) {
    const int c[3] = {i % 40 - 20, (i / 40) % 40 - 20, i / 1600};
    Eigen::Vector3f p;
    for (int a = 0; a < 3; ++a) p[a] = static_cast<float>(0.05 * c[a] + 0.025 + jitter(rng));
    out.push_back(p);
  }
  return out;
}

TEST(ScanStore, PacksSixBytesAPointWithinHalfAQuantum) {
  ScanStore store(0.05, 0.0);
  const PointCloud in = voxel_points(2000, 3);
  store.add(12.5, in);
  PointCloud out;
  ASSERT_TRUE(store.find(12.5, 0.0, &out));
  ASSERT_EQ(out.size(), in.size());  // one point a voxel: every point survives the filter
  // Each held point is the packing of one input point (its own voxel): nearest input within
  // half a quantum on each axis.
  int matched = 0;
  for (const auto& q : out) {
    double best = 1e9;
    for (const auto& p : in) best = std::min(best, static_cast<double>((p - q).cwiseAbs().maxCoeff()));
    matched += best <= 0.5 * ScanStore::kQuantum_m + 1e-6 ? 1 : 0;
  }
  EXPECT_EQ(matched, static_cast<int>(out.size()));
  EXPECT_EQ(store.dropped_out_of_range(), 0);
  // Six bytes a point held (three int16), half of an Eigen::Vector3f cloud.
  EXPECT_NEAR(store.megabytes() * 1024.0 * 1024.0, 6.0 * static_cast<double>(out.size()), 1.0);
}

TEST(ScanStore, PointsBeyondThePackedRangeOrNotFiniteAreCountedNotWrapped) {
  ScanStore store(0.05, 0.0);
  const float far = static_cast<float>(ScanStore::kMaxAbs_m + 1.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  PointCloud in = {{1.0f, 2.0f, 0.5f}, {far, 0.0f, 0.0f}, {0.0f, -far, 0.0f}, {nan, 0.0f, 0.0f}};
  store.add(3.0, in);
  PointCloud out;
  ASSERT_TRUE(store.find(3.0, 0.0, &out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].x(), 1.0, 0.0025);
  EXPECT_NEAR(out[0].y(), 2.0, 0.0025);
  EXPECT_GE(store.dropped_out_of_range(), 2);  // the voxel filter may already drop the NaN
}

TEST(ScanStore, FindTakesTheNearestStampWithinTheTolerance) {
  ScanStore store(0.05, 0.0);
  store.add(10.0, {{1.0f, 0.0f, 0.0f}});
  store.add(10.00008, {{2.0f, 0.0f, 0.0f}});
  store.add(20.0, {{3.0f, 0.0f, 0.0f}});
  PointCloud out;
  EXPECT_FALSE(store.find(15.0, 1e-4, &out));
  ASSERT_TRUE(store.find(10.00007, 1e-4, &out));
  EXPECT_NEAR(out.at(0).x(), 2.0, 0.0025);
  ASSERT_TRUE(store.find(9.99995, 1e-4, &out));
  EXPECT_NEAR(out.at(0).x(), 1.0, 0.0025);
  EXPECT_FALSE(store.find(20.001, 1e-4, &out));
}

TEST(ScanStore, OverTheBudgetEveryScanIsCoarsenedAndTheNoticeSaysSo) {
  const PointCloud in = voxel_points(20000, 5);
  ScanStore unbounded(0.05, 0.0);
  unbounded.add(0.0, in);
  const double one_mb = unbounded.megabytes();
  // Room for two scans at 5 cm: the third forces a coarsening to 10 cm.
  ScanStore store(0.05, 2.5 * one_mb);
  EXPECT_EQ(store.add(0.0, in), "");
  EXPECT_EQ(store.add(1.0, in), "");
  const std::string notice = store.add(2.0, in);
  EXPECT_NE(notice.find("re-voxelised 0.05 -> 0.10 m"), std::string::npos) << notice;
  EXPECT_EQ(store.coarsenings(), 1);
  EXPECT_DOUBLE_EQ(store.voxel_m(), 0.1);
  EXPECT_LE(store.megabytes(), 2.5 * one_mb);
  EXPECT_EQ(store.size(), 3u);
}

TEST(ScanStore, ReplacingAScanUnderTheSameStampDoesNotCountItTwice) {
  const PointCloud in = voxel_points(5000, 6);
  ScanStore store(0.05, 0.0);
  store.add(4.0, in);
  const double once = store.megabytes();
  store.add(4.0, in);
  EXPECT_DOUBLE_EQ(store.megabytes(), once);
}

}  // namespace
}  // namespace orchard::mapping::app
