#include "planner/core/astar.hpp"
#include "planner/core/tests/grid_path_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>


namespace orchard::planner {
namespace {

// Independent reference: plain Dijkstra with the same move rules.
double dijkstra(const std::vector<uint8_t>& blocked, int w, int h, Eigen::Vector2i s, Eigen::Vector2i t) {
  std::vector<double> dist(blocked.size(), INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[s.y() * w + s.x()] = 0.0;
  q.push({0.0, s.y() * w + s.x()});
  while (!q.empty()) {
    auto [d, i] = q.top();
    q.pop();
    if (d > dist[i]) continue;
    const int x = i % w, y = i / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        if (blocked[ny * w + nx]) continue;
        if (dx != 0 && dy != 0 && (blocked[y * w + nx] || blocked[ny * w + x])) continue;
        const double nd = d + ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        if (nd < dist[ny * w + nx]) {
          dist[ny * w + nx] = nd;
          q.push({nd, ny * w + nx});
        }
      }
    }
  }
  return dist[t.y() * w + t.x()];
}

using testing::expect_valid_path;

class RandomMaps : public ::testing::TestWithParam<bool> {};

TEST_P(RandomMaps, MatchDijkstraAndNeverCrossObstacles) {
  std::mt19937 rng(1234);
  AStar astar(AStarConfig{.use_cost = false, .jump_points = GetParam()});
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 20 + trial % 17, h = 15 + trial % 11;
    std::vector<uint8_t> blocked(w * h);
    std::bernoulli_distribution occ(0.1 + 0.005 * trial);
    for (auto& b : blocked) b = occ(rng);
    std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1);
    Eigen::Vector2i s(ux(rng), uy(rng)), t(ux(rng), uy(rng));
    blocked[s.y() * w + s.x()] = 0;
    blocked[t.y() * w + t.x()] = 0;
    const double ref = dijkstra(blocked, w, h, s, t);
    const GridPathResult r = astar.plan({w, h, blocked, {}}, s, t);
    if (std::isinf(ref)) {
      EXPECT_FALSE(r.found);
      EXPECT_NE(r.reason.find("unreachable"), std::string::npos);
      continue;
    }
    ASSERT_TRUE(r.found) << r.reason;
    EXPECT_NEAR(r.length_cells, ref, 1e-9);
    expect_valid_path(r, blocked, w);
  }
}

INSTANTIATE_TEST_SUITE_P(AStarAndJumpPoints, RandomMaps, ::testing::Values(false, true));

TEST(AStar, NoCornerCuttingBetweenDiagonalObstacles) {
  // 3x3 with obstacles at (1,0) and (0,1): (0,0)->(1,1) must not squeeze through.
  std::vector<uint8_t> b = {0, 1, 0, 1, 0, 0, 0, 0, 0};
  AStar astar;
  const GridPathResult r = astar.plan({3, 3, b, {}}, {0, 0}, {1, 1});
  EXPECT_FALSE(r.found);
}

TEST(AStar, ClearanceCostPushesPathAway) {
  const int w = 40, h = 21;
  std::vector<uint8_t> b(w * h, 0);
  std::vector<float> cost(w * h, 0.0f);
  for (int y = 0; y < 10; ++y) for (int x = 0; x < w; ++x) cost[y * w + x] = 5.0f;  // expensive south half
  AStar astar;
  const GridPathResult r = astar.plan({w, h, b, cost}, {0, 10}, {39, 10});
  ASSERT_TRUE(r.found);
  for (const auto& c : r.cells) EXPECT_GE(c.y(), 10);
  // And the result is reproducible with reused buffers.
  const GridPathResult r2 = astar.plan({w, h, b, cost}, {0, 10}, {39, 10});
  EXPECT_EQ(r.cells, r2.cells);
  EXPECT_EQ(r.expansions, r2.expansions);
}

TEST(AStar, TurnPenaltyReducesHeadingChanges) {
  const int w = 30, h = 30;
  std::vector<uint8_t> b(w * h, 0);
  auto turns = [](const GridPathResult& r) {
    int n = 0;
    for (std::size_t i = 2; i < r.cells.size(); ++i) n += (r.cells[i] - r.cells[i - 1]) != (r.cells[i - 1] - r.cells[i - 2]);
    return n;
  };
  AStar plain(AStarConfig{.use_cost = false, .jump_points = false});
  AStar smooth(AStarConfig{.use_cost = false, .turn_penalty = 0.5});
  const auto a = plain.plan({w, h, b, {}}, {0, 0}, {29, 13});
  const auto c = smooth.plan({w, h, b, {}}, {0, 0}, {29, 13});
  ASSERT_TRUE(a.found && c.found);
  EXPECT_LE(turns(c), 1);
  EXPECT_LE(turns(c), turns(a));
  EXPECT_NEAR(c.length_cells, a.length_cells, 1e-9);  // still a shortest path here
}

TEST(AStar, BlockedEndsAndOutsideGiveReasons) {
  std::vector<uint8_t> b(25, 0);
  b[12] = 1;
  AStar astar;
  EXPECT_NE(astar.plan({5, 5, b, {}}, {2, 2}, {0, 0}).reason.find("start"), std::string::npos);
  EXPECT_NE(astar.plan({5, 5, b, {}}, {0, 0}, {2, 2}).reason.find("goal"), std::string::npos);
  EXPECT_NE(astar.plan({5, 5, b, {}}, {0, 0}, {7, 2}).reason.find("outside"), std::string::npos);
}

}  // namespace
}  // namespace orchard::planner
