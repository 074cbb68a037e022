#include "planner/core/line_of_sight.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <random>

#include "planner/core/astar.hpp"

namespace orchard::planner {
namespace {

CostMap random_map(unsigned seed) {
  common::OccupancyGrid g(120, 80, 0.1, -1.0, 2.0, 0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-1.0, 11.0), y(2.0, 10.0);
  for (int i = 0; i < 12; ++i) g.fill_disc_m(x(rng), y(rng), 0.3, 100);
  CostMapConfig c;
  c.robot_half_width_m = 0.2;
  c.inflation_margin_m = 0.05;
  return CostMap(g, c);
}

TEST(LineOfSight, AgreesWithDenseSampling) {
  const CostMap m = random_map(5);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> x(-0.9, 10.9), y(2.1, 9.9);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector2d a(x(rng), y(rng)), b(x(rng), y(rng));
    bool dense_free = true;
    for (double t = 0; t <= 1.0; t += 1e-4) dense_free = dense_free && m.is_free_m(a + t * (b - a));
    if (segment_free(m, a, b)) {
      EXPECT_TRUE(dense_free) << a.transpose() << " " << b.transpose();
    }
    if (!dense_free) {
      EXPECT_FALSE(segment_free(m, a, b));
    }
  }
}

TEST(LineOfSight, PrunedAStarPathKeepsLineOfSightAndShortens) {
  const CostMap m = random_map(11);
  AStar astar;
  // Free cells nearest two opposite corners.
  std::optional<Eigen::Vector2i> s, t;
  for (int k = 0; k < 60 && !(s && t); ++k) {
    if (!s && !m.is_blocked(2 + k, 2)) s = Eigen::Vector2i(2 + k, 2);
    if (!t && !m.is_blocked(m.width() - 3 - k, m.height() - 3)) t = Eigen::Vector2i(m.width() - 3 - k, m.height() - 3);
  }
  ASSERT_TRUE(s && t);
  const GridPathResult r = astar.plan({m.width(), m.height(), m.blocked(), m.clearance_cost()}, *s, *t);
  ASSERT_TRUE(r.found) << r.reason;
  const auto pts = cells_to_points(m, r.cells);
  const auto pruned = prune_line_of_sight(m, pts);
  EXPECT_LT(pruned.size(), pts.size() / 5);
  EXPECT_EQ(pruned.front(), pts.front());
  EXPECT_EQ(pruned.back(), pts.back());
  double len = 0.0;
  for (std::size_t i = 1; i < pruned.size(); ++i) {
    EXPECT_TRUE(segment_free(m, pruned[i - 1], pruned[i]));
    len += (pruned[i] - pruned[i - 1]).norm();
  }
  EXPECT_LE(len, r.length_cells * m.resolution_m() + 1e-9);
}

}  // namespace
}  // namespace orchard::planner
