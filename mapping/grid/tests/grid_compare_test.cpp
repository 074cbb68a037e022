#include <gtest/gtest.h>

#include "mapping/grid/navigation_grid.hpp"

namespace orchard::mapping::grid {
namespace {

using common::OccupancyGrid;

TEST(CompareObstacles, IdenticalShiftedAndForeignLattices) {
  OccupancyGrid truth(20, 10, 0.1, 0.0, 0.0, OccupancyGrid::kFree);
  for (int y = 2; y < 5; ++y) {
    for (int x = 5; x < 11; ++x) truth.at(x, y) = OccupancyGrid::kOccupied;  // 6 x 3 cells
  }
  const GridComparison same = compare_obstacles(truth, truth);
  EXPECT_DOUBLE_EQ(same.iou, 1.0);
  EXPECT_EQ(same.truth_occupied, 18);

  // One cell to the right: 15 shared of 21 in the union.
  OccupancyGrid shifted(20, 10, 0.1, 0.1, 0.0, OccupancyGrid::kFree);
  shifted.cells = truth.cells;
  const GridComparison s0 = compare_obstacles(shifted, truth);
  EXPECT_EQ(s0.intersection, 15);
  EXPECT_EQ(s0.union_cells, 21);
  EXPECT_NEAR(s0.iou, 15.0 / 21.0, 1e-12);
  EXPECT_DOUBLE_EQ(compare_obstacles(shifted, truth, 1).iou, 1.0);

  // Finer estimate lattice covering the same rectangle, plus a stray obstacle outside.
  OccupancyGrid fine(80, 40, 0.05, -1.0, 0.0, OccupancyGrid::kUnknown);
  for (int y = 4; y < 10; ++y) {
    for (int x = 30; x < 42; ++x) fine.at(x, y) = OccupancyGrid::kOccupied;  // [0.5,1.1)x[0.2,0.5)
  }
  fine.at(10, 20) = OccupancyGrid::kOccupied;  // x = -0.475: outside the truth grid
  const GridComparison f = compare_obstacles(fine, truth);
  EXPECT_EQ(f.intersection, 18);
  EXPECT_EQ(f.union_cells, 18);  // the stray obstacle lies where the truth is silent
  EXPECT_EQ(f.estimate_outside, 1);
  EXPECT_NEAR(f.recall, 1.0, 1e-12);
  EXPECT_NEAR(f.precision, 1.0, 1e-12);

  // A false obstacle inside the truth's extent counts; one on an unknown truth cell does not.
  OccupancyGrid est = truth;
  est.at(0, 0) = OccupancyGrid::kOccupied;
  OccupancyGrid truth_unknown = truth;
  truth_unknown.at(19, 9) = OccupancyGrid::kUnknown;
  est.at(19, 9) = OccupancyGrid::kOccupied;
  const GridComparison u = compare_obstacles(est, truth_unknown);
  EXPECT_EQ(u.intersection, 18);
  EXPECT_EQ(u.union_cells, 19);
  EXPECT_EQ(u.estimate_outside, 1);

  OccupancyGrid empty(20, 10, 0.1, 0.0, 0.0, OccupancyGrid::kFree);
  EXPECT_DOUBLE_EQ(compare_obstacles(empty, truth).iou, 0.0);
}

}  // namespace
}  // namespace orchard::mapping::grid
