#include "tools/vineyard/truth_grid.hpp"

#include <gtest/gtest.h>

#include <random>

#include "tools/vineyard/raycast.hpp"
#include "tools/vineyard/tests/test_util.hpp"

namespace orchard::vineyard {
namespace {

using common::OccupancyGrid;

class TruthGridTest : public ::testing::Test {
 protected:
  World world_ = build_world(testing::small_world_config());
  TruthGridConfig config_;
  OccupancyGrid grid_ = make_truth_grid(world_, config_);
};

TEST_F(TruthGridTest, ExtentAndEveryPostAndTrunkOccupied) {
  EXPECT_NEAR(grid_.width_m(), 24.0 + 2 * config_.margin_m, 0.1);
  EXPECT_NEAR(grid_.origin_x_m, -config_.margin_m, 1e-12);
  for (const Cylinder& c : world_.cylinders) {
    if (!grid_.contains(c.cx, c.cy)) continue;
    const auto cell = grid_.world_to_cell(c.cx, c.cy);
    EXPECT_EQ(grid_.at(cell->x(), cell->y()), OccupancyGrid::kOccupied) << c.cx << " " << c.cy;
  }
}

TEST_F(TruthGridTest, LanesAreFreeAndRowsMostlyOccupied) {
  int row_cells = 0, row_occupied = 0;
  for (int k = 0; k + 1 < static_cast<int>(world_.rows.size()); ++k) {
    const double lane = world_.lane_x_m(k);
    for (double y = world_.row_y0_m(); y < world_.row_y1_m(); y += 0.1) {
      const auto c = grid_.world_to_cell(lane, y);
      EXPECT_EQ(grid_.at(c->x(), c->y()), OccupancyGrid::kFree) << lane << " " << y;
    }
  }
  for (const Row& r : world_.rows) {
    for (double y = r.start_m.y(); y < r.end_m.y(); y += 0.1) {
      const auto c = grid_.world_to_cell(r.start_m.x() + 0.01, y);
      ++row_cells;
      row_occupied += grid_.at(c->x(), c->y()) == OccupancyGrid::kOccupied;
    }
  }
  // Wires run the whole row inside the band, so every row cell holds an obstacle.
  EXPECT_EQ(row_occupied, row_cells);
}

// Independent check by ray casting: a vertical ray through a cell's centre that meets a
// standing surface inside the band proves the cell is occupied.
TEST_F(TruthGridTest, VerticalRaysInTheBandAgreeWithTheGrid) {
  const Scene scene(world_, SceneConfig{.include_ground = false});
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> ux(0, grid_.width - 1), uy(0, grid_.height - 1);
  int proven = 0;
  for (int i = 0; i < 200000; ++i) {
    const int cx = ux(rng), cy = uy(rng);
    const Eigen::Vector2d p = grid_.cell_center(cx, cy);
    const double g = world_.ground.height(p.x(), p.y());
    const Eigen::Vector3f top(p.x(), p.y(), g + config_.band_high_m);
    const RayHit h = scene.cast(top, Eigen::Vector3f(0, 0, -1),
                                config_.band_high_m - config_.band_low_m);
    if (!h.hit || !is_obstacle(h.material)) continue;
    ++proven;
    EXPECT_EQ(grid_.at(cx, cy), OccupancyGrid::kOccupied) << p.transpose();
  }
  EXPECT_GT(proven, 1000);
}

}  // namespace
}  // namespace orchard::vineyard
