#include "planner/core/cost_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace orchard::planner {
namespace {

TEST(DistanceTransform, MatchesBruteForce) {
  std::mt19937 rng(7);
  const int w = 37, h = 23;
  std::vector<uint8_t> marked(w * h);
  std::bernoulli_distribution b(0.03);
  for (auto& m : marked) m = b(rng);
  marked[5] = 1;
  const auto dt = distance_transform(w, h, marked);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double best = INFINITY;
      for (int j = 0; j < h; ++j) for (int i = 0; i < w; ++i) if (marked[j * w + i]) best = std::min(best, std::hypot(i - x, j - y));
      ASSERT_NEAR(dt[y * w + x], best, 1e-4) << x << "," << y;
    }
  }
}

TEST(DistanceTransform, EmptyIsInfinite) {
  const auto dt = distance_transform(4, 3, std::vector<uint8_t>(12, 0));
  for (float d : dt) EXPECT_TRUE(std::isinf(d));
}

common::OccupancyGrid wall_grid() {
  common::OccupancyGrid g(100, 60, 0.1, 0.0, 0.0, common::OccupancyGrid::kFree);
  g.fill_rect_m(4.0, 0.0, 4.5, 6.0, common::OccupancyGrid::kOccupied);  // wall x in [4, 4.5]
  return g;
}

TEST(CostMap, InflatesByHalfWidthPlusMargin) {
  CostMapConfig c;
  c.robot_half_width_m = 0.3;
  c.inflation_margin_m = 0.2;
  const CostMap m(wall_grid(), c);
  // Free at 0.55 m from the wall face, blocked at 0.45 m.
  EXPECT_TRUE(m.is_free_m({3.0 - 0.05, 3.0}));
  EXPECT_TRUE(m.is_free_m({4.5 + 0.55, 3.0}));
  EXPECT_FALSE(m.is_free_m({4.5 + 0.45, 3.0}));
  EXPECT_FALSE(m.is_free_m({4.0 - 0.45, 3.0}));
  // Clearance cost decays with distance.
  const auto& cost = m.clearance_cost();
  const auto& g = m.grid();
  EXPECT_GT(cost[g.index(52, 30)], cost[g.index(60, 30)]);
  EXPECT_GT(cost[g.index(60, 30)], cost[g.index(80, 30)]);
  EXPECT_NEAR(cost[g.index(51, 30)], c.clearance_weight * std::exp(-(0.65 - 0.5) / c.clearance_decay_m), 1e-5);  // centre 5.15 m, wall face 4.5 m
}

TEST(CostMap, UnknownBlocksUnlessConfigured) {
  common::OccupancyGrid g(20, 20, 0.1, 0.0, 0.0, common::OccupancyGrid::kFree);
  g.at(10, 10) = common::OccupancyGrid::kUnknown;
  CostMapConfig c;
  c.robot_half_width_m = 0.05;
  c.inflation_margin_m = 0.0;
  EXPECT_TRUE(CostMap(g, c).is_blocked(10, 10));
  c.unknown_is_obstacle = false;
  EXPECT_FALSE(CostMap(g, c).is_blocked(10, 10));
}

TEST(CostMap, FootprintAgreesWithDenseSampling) {
  common::OccupancyGrid g(80, 80, 0.1, 0.0, 0.0, common::OccupancyGrid::kFree);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 79);
  for (int i = 0; i < 25; ++i) g.at(u(rng), u(rng)) = 100;
  CostMapConfig c;
  c.robot_half_width_m = 0.35;
  c.robot_length_m = 1.0;
  const CostMap m(g, c);
  std::uniform_real_distribution<double> ux(0.8, 7.2), uyaw(-M_PI, M_PI);
  int agree = 0, total = 0;
  for (int k = 0; k < 400; ++k) {
    const double x = ux(rng), y = ux(rng), yaw = uyaw(rng);
    // Reference: does any point of a dense lattice over the rectangle fall in an obstacle cell?
    bool hit = false;
    for (double a = -0.5; a <= 0.5 && !hit; a += 0.01) {
      for (double b = -0.35; b <= 0.35 && !hit; b += 0.01) {
        const double px = x + a * std::cos(yaw) - b * std::sin(yaw), py = y + a * std::sin(yaw) + b * std::cos(yaw);
        const auto cell = g.world_to_cell(px, py);
        hit = cell && g.at(cell->x(), cell->y()) == 100;
      }
    }
    const bool free = m.footprint_free(x, y, yaw);
    ++total;
    agree += free == !hit;
    if (hit) {  // never claims free when hit
      EXPECT_FALSE(free) << x << "," << y << "," << yaw;
    }
  }
  EXPECT_GE(agree, total - 8);  // lattice at 1 cm may miss sliver overlaps
}

TEST(CostMap, FootprintOutsideMapIsNotFree) {
  const CostMap m(common::OccupancyGrid(50, 50, 0.1, 0.0, 0.0, 0), CostMapConfig{});
  EXPECT_TRUE(m.footprint_free(2.5, 2.5, 0.3));
  EXPECT_FALSE(m.footprint_free(0.2, 2.5, 0.0));
}

TEST(CostMap, RejectsBadConfig) {
  CostMapConfig c;
  c.robot_half_width_m = -1.0;
  EXPECT_THROW(CostMap(common::OccupancyGrid(5, 5, 0.1, 0, 0, 0), c), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::planner
