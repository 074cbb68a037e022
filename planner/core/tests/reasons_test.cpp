#include "planner/core/reasons.hpp"

#include <gtest/gtest.h>

namespace orchard::planner {
namespace {

TEST(Reasons, PointsInMetresWithTwoDecimals) {
  EXPECT_EQ(xy({3.5, -1.254}), "(3.50, -1.25)");
  EXPECT_EQ(xy({0.0, 12.0}), "(0.00, 12.00)");
}

TEST(Reasons, NamesTheEndOutsideTheMapOrInAnObstacle) {
  // 10 m x 6 m, a wall at x in [4, 4.5]: inflated by 0.35 + 0.15 m on each side.
  common::OccupancyGrid g(100, 60, 0.1, 0.0, 0.0, common::OccupancyGrid::kFree);
  g.fill_rect_m(4.0, 0.0, 4.5, 6.0, common::OccupancyGrid::kOccupied);
  const CostMap map(g, CostMapConfig{});
  EXPECT_EQ(why_not_free(map, "start", {2.0, 3.0}), std::nullopt);
  EXPECT_EQ(why_not_free(map, "start", {-3.0, 10.0}), "start (-3.00, 10.00) lies outside the map");
  EXPECT_EQ(why_not_free(map, "goal", {4.25, 3.0}),
            "goal (4.25, 3.00) lies inside an obstacle or its inflation");
  EXPECT_EQ(why_not_free(map, "goal", {4.9, 3.0}),
            "goal (4.90, 3.00) lies inside an obstacle or its inflation");  // in the inflation
}

}  // namespace
}  // namespace orchard::planner
