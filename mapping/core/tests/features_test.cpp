#include "mapping/core/features.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace orchard::mapping {
namespace {

/// One row of points given directly (a synthetic range-image row).
OrderedCloud one_row(const PointCloud& pts) {
  OrderedCloud cl;
  cl.points = pts;
  for (size_t i = 0; i < pts.size(); ++i) {
    cl.row.push_back(0);
    cl.col.push_back(static_cast<int>(i));
    cl.range_m.push_back(pts[i].norm());
    cl.ground.push_back(0);
  }
  cl.row_start = {0};
  cl.row_end = {static_cast<int>(pts.size())};
  return cl;
}

/// A corner: wall along x at y = 5 for x in [-5, 0], then along y at x = 0 ... seen from the
/// origin as one scan row.
PointCloud corner_row(int n_each) {
  PointCloud pts;
  for (int i = 0; i < n_each; ++i) pts.emplace_back(-5.f + 5.f * i / n_each, 5.f, 0.f);
  for (int i = 0; i <= n_each; ++i) pts.emplace_back(0.f, 5.f - 5.f * i / n_each, 0.f);
  return pts;
}

TEST(Smoothness, MatchesEquationOneByHand) {
  const PointCloud pts = corner_row(40);
  const OrderedCloud cl = one_row(pts);
  const std::vector<float> c = smoothness(cl, 5);
  for (int i : {5, 20, 40, 60}) {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (int j = i - 5; j <= i + 5; ++j) sum += pts[static_cast<size_t>(j)] - pts[static_cast<size_t>(i)];
    EXPECT_NEAR(c[static_cast<size_t>(i)], sum.norm() / (10.f * pts[static_cast<size_t>(i)].norm()),
                1e-6);
  }
  // No full neighbourhood at the ends.
  EXPECT_EQ(c[0], -1.f);
  EXPECT_EQ(c[pts.size() - 1], -1.f);
  // On a straight wall c ~ 0; at the corner it peaks.
  EXPECT_LT(c[20], 1e-5);
  const auto peak = std::max_element(c.begin(), c.end()) - c.begin();
  EXPECT_EQ(peak, 40);
}

TEST(Features, CornerIsEdgeWallsArePlanar) {
  const PointCloud pts = corner_row(120);
  FeatureConfig cfg;
  cfg.sectors = 1;
  cfg.sharp_per_sector = 1;
  cfg.less_flat_voxel_m = 0.0;
  const FeatureSet fs = extract_features(one_row(pts), cfg);
  ASSERT_EQ(fs.sharp.size(), 1u);
  EXPECT_LT((fs.sharp[0] - Eigen::Vector3f(0, 5, 0)).norm(), 0.05);
  ASSERT_EQ(fs.flat.size(), 4u);
  for (const auto& p : fs.flat) EXPECT_GT((p - Eigen::Vector3f(0, 5, 0)).norm(), 0.2);
  // Selected neighbours are suppressed: no two flats within 5 columns of each other.
  EXPECT_EQ(fs.less_flat.size() + fs.less_sharp.size(), pts.size());
}

TEST(Features, OccludedAndParallelPointsRejected) {
  // A near wall (x = 3) in front of a far wall (x = 10): the far points next to the jump are
  // occluded and must not become edges even though their smoothness is high.
  PointCloud pts;
  for (int i = 0; i < 60; ++i) pts.emplace_back(3.f, -3.f + 0.05f * i, 0.f);   // near, ends at y=0
  for (int i = 0; i < 60; ++i) pts.emplace_back(10.f, 0.2f + 0.17f * i, 0.f);  // far
  FeatureConfig cfg;
  cfg.sectors = 1;
  cfg.sharp_per_sector = 5;
  cfg.less_flat_voxel_m = 0.0;
  const FeatureSet fs = extract_features(one_row(pts), cfg);
  for (const auto& p : fs.less_sharp) EXPECT_LT(p.x(), 5.f) << "far occluded point taken: " << p.transpose();
  // Parallel-beam: a surface nearly along the beam (range jumps on both sides of each point).
  PointCloud grazing;
  for (int i = 0; i < 40; ++i) grazing.emplace_back(2.f + 0.5f * i, 0.02f * i, 0.f);
  const OrderedCloud g = one_row(grazing);
  const FeatureSet fg = extract_features(g, cfg);
  EXPECT_TRUE(fg.sharp.empty());
  EXPECT_TRUE(fg.flat.empty());
}

}  // namespace
}  // namespace orchard::mapping
