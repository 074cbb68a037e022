// PointIndex (nanoflann over our own vector) against brute-force nearest neighbours.
#include "mapping/core/registration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace orchard::mapping {
namespace {

PointCloud random_cloud(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-10.f, 10.f);
  PointCloud pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), 0.2f * u(rng));
  return pts;
}

/// Squared distances to every point, sorted (the reference).
std::vector<std::pair<float, int>> brute_force(const PointCloud& pts, const Eigen::Vector3f& q) {
  std::vector<std::pair<float, int>> d;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    d.emplace_back((pts[static_cast<size_t>(i)] - q).squaredNorm(), i);
  std::sort(d.begin(), d.end());
  return d;
}

TEST(PointIndex, NearestAndKnnMatchBruteForce) {
  const PointCloud pts = random_cloud(3000, 7);
  const PointIndex index(pts);
  const PointCloud queries = random_cloud(300, 8);
  for (const auto& q : queries) {
    const auto ref = brute_force(pts, q);
    float d2 = -1.f;
    const int j = index.nearest(q, 100.f, &d2);
    ASSERT_GE(j, 0);
    EXPECT_FLOAT_EQ(d2, ref[0].first);
    EXPECT_FLOAT_EQ((pts[static_cast<size_t>(j)] - q).squaredNorm(), ref[0].first);
    int ids[8];
    float dk[8];
    ASSERT_EQ(index.knn(q, 8, ids, dk), 8);
    for (int k = 0; k < 8; ++k) EXPECT_FLOAT_EQ(dk[k], ref[static_cast<size_t>(k)].first) << k;
    // The radius bound: nothing found when the nearest point is farther.
    const float r = std::sqrt(ref[0].first) * 0.99f;
    EXPECT_EQ(index.nearest(q, r, &d2), -1);
  }
}

TEST(PointIndex, EmptyAndMovedIndexes) {
  const PointIndex empty(PointCloud{});
  float d2;
  int id;
  EXPECT_EQ(empty.nearest(Eigen::Vector3f::Zero(), 10.f, &d2), -1);
  EXPECT_EQ(empty.knn(Eigen::Vector3f::Zero(), 3, &id, &d2), 0);
  PointIndex a(random_cloud(100, 3));
  const Eigen::Vector3f q(1, 2, 0);
  const int before = a.nearest(q, 100.f, &d2);
  PointIndex b(std::move(a));  // the tree must follow its points
  EXPECT_EQ(b.nearest(q, 100.f, &d2), before);
  PointIndex c(PointCloud{});
  c = std::move(b);
  EXPECT_EQ(c.nearest(q, 100.f, &d2), before);
}

}  // namespace
}  // namespace orchard::mapping
