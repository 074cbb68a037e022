#include "common/grid_map.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace orchard::common {
namespace {

TEST(OccupancyGrid, CellWorldRoundTrip) {
  OccupancyGrid g(40, 30, 0.25, -2.0, 3.0, OccupancyGrid::kFree);
  EXPECT_EQ(g.size(), 1200u);
  EXPECT_DOUBLE_EQ(g.width_m(), 10.0);
  EXPECT_DOUBLE_EQ(g.height_m(), 7.5);
  for (int cy = 0; cy < g.height; cy += 7) {
    for (int cx = 0; cx < g.width; cx += 5) {
      const Eigen::Vector2d c = g.cell_center(cx, cy);
      EXPECT_DOUBLE_EQ(c.x(), -2.0 + 0.25 * (cx + 0.5));
      const auto back = g.world_to_cell(c.x(), c.y());
      ASSERT_TRUE(back.has_value());
      EXPECT_EQ(back->x(), cx);
      EXPECT_EQ(back->y(), cy);
    }
  }
  // Corners: the origin belongs to cell (0,0); the far edge is outside.
  EXPECT_EQ(*g.world_to_cell(-2.0, 3.0), Eigen::Vector2i(0, 0));
  EXPECT_FALSE(g.world_to_cell(8.0, 4.0).has_value());
  EXPECT_FALSE(g.world_to_cell(-2.01, 4.0).has_value());
  EXPECT_EQ(g.world_to_cell_unchecked(-2.01, 2.99), Eigen::Vector2i(-1, -1));
}

TEST(OccupancyGrid, RowMajorXFastest) {
  OccupancyGrid g(5, 4, 1.0, 0.0, 0.0, OccupancyGrid::kFree);
  g.at(3, 2) = 100;
  EXPECT_EQ(g.cells[2 * 5 + 3], 100);
  EXPECT_EQ(g.index(4, 3), 19u);
}

TEST(OccupancyGrid, FillShapes) {
  OccupancyGrid g(20, 20, 0.5, 0.0, 0.0, OccupancyGrid::kFree);
  g.fill_rect_m(1.0, 1.0, 2.0, 3.0, 100);  // centres 1.25, 1.75 in x; 1.25..2.75 in y
  int n = 0;
  for (auto v : g.cells) n += v == 100;
  EXPECT_EQ(n, 2 * 4);
  g.fill_disc_m(7.5, 7.5, 0.6, 50);
  EXPECT_EQ(g.at(14, 14), 50);  // centre 7.25
  EXPECT_EQ(g.at(15, 15), 50);
  EXPECT_EQ(g.at(17, 15), 0);
}

TEST(OccupancyGrid, ValidateRejectsBadGrids) {
  OccupancyGrid g(3, 3, 0.1, 0.0, 0.0);
  EXPECT_NO_THROW(validate_grid(g));
  g.cells.pop_back();
  EXPECT_THROW(validate_grid(g), std::invalid_argument);
  g.cells.push_back(-5);
  EXPECT_THROW(validate_grid(g), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(0, 3, 0.1, 0, 0), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(3, 3, -0.1, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::common
