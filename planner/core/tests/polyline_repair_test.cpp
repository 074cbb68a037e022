#include "planner/core/polyline_repair.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard::planner {
namespace {

using common::SegmentKind;

common::OccupancyGrid free_grid() {
  return common::OccupancyGrid(400, 300, 0.1, -5.0, -5.0, common::OccupancyGrid::kFree);
}

Waypoint wp(double x, double y, bool fixed = false) { return {{x, y}, SegmentKind::kTransit, fixed}; }

// Independent check of a straight segment against the grid: every cell whose centre is within
// the footprint half width plus half a cell of the segment must be free.
bool segment_clear(const common::OccupancyGrid& g, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b, double half_width_m) {
  for (int cy = 0; cy < g.height; ++cy) {
    for (int cx = 0; cx < g.width; ++cx) {
      if (g.at(cx, cy) < 50) continue;
      const Eigen::Vector2d c = g.cell_center(cx, cy);
      const Eigen::Vector2d ab = b - a;
      const double u = std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      if ((a + u * ab - c).norm() < half_width_m) return false;
    }
  }
  return true;
}

TEST(PolylineRepair, SmoothablePolylineIsKept) {
  const common::OccupancyGrid g = free_grid();
  const CostMap map(g, CostMapConfig{});
  const SmoothingConfig c;
  const std::vector<Waypoint> in = {wp(0, 0), wp(10, 0), wp(10, 10), wp(20, 10)};
  const RepairResult r = repair_for_smoothing(map, in, c);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.waypoints.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) EXPECT_TRUE(r.waypoints[i].p_m.isApprox(in[i].p_m));
}

TEST(PolylineRepair, CloseCornersAreMergedIntoOneSmoothableCorner) {
  // A staircase step too short for two corners under R_min: A* polylines look like this.
  const common::OccupancyGrid g = free_grid();
  const CostMap map(g, CostMapConfig{});
  SmoothingConfig c;
  c.r_min_m = 1.5;
  const std::vector<Waypoint> in = {wp(0, 0), wp(10, 0), wp(10.4, 0.4), wp(10.4, 10)};
  ASSERT_FALSE(smooth_polyline(in, c).ok);  // the problem is real
  const RepairResult r = repair_for_smoothing(map, in, c);
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_LT(r.waypoints.size(), in.size());
  EXPECT_TRUE(r.waypoints.front().p_m.isApprox(in.front().p_m));
  EXPECT_TRUE(r.waypoints.back().p_m.isApprox(in.back().p_m));
  // The result is what smoothing needs: every corner gets its G2 curve under R_min.
  EXPECT_TRUE(smooth_polyline(r.waypoints, c).ok);
  for (std::size_t i = 1; i < r.waypoints.size(); ++i) {
    EXPECT_TRUE(segment_clear(g, r.waypoints[i - 1].p_m, r.waypoints[i].p_m, 0.35));
  }
  // The merge point is the intersection of the outer lines y = 0 and x = 10.4.
  ASSERT_EQ(r.waypoints.size(), 3u);
  EXPECT_NEAR(r.waypoints[1].p_m.x(), 10.4, 1e-9);
  EXPECT_NEAR(r.waypoints[1].p_m.y(), 0.0, 1e-9);
}

TEST(PolylineRepair, FixedVerticesNeverMove) {
  const common::OccupancyGrid g = free_grid();
  const CostMap map(g, CostMapConfig{});
  SmoothingConfig c;
  c.r_min_m = 1.5;
  const std::vector<Waypoint> in = {wp(0, 0), wp(10, 0, true), wp(10.4, 0.4), wp(10.4, 10)};
  const RepairResult r = repair_for_smoothing(map, in, c);
  ASSERT_TRUE(r.ok) << r.reason;
  bool kept = false;
  for (const auto& w : r.waypoints) kept |= w.fixed && w.p_m.isApprox(Eigen::Vector2d(10, 0));
  EXPECT_TRUE(kept);
  EXPECT_TRUE(smooth_polyline(r.waypoints, c).ok);
}

TEST(PolylineRepair, NoRoomNamesTheSegment) {
  // A narrow corridor with a step: the shortcuts all cross the walls.
  common::OccupancyGrid g = free_grid();
  g.fill_rect_m(-5.0, -5.0, 35.0, 25.0, common::OccupancyGrid::kOccupied);
  g.fill_rect_m(-1.0, -0.5, 10.5, 0.5, common::OccupancyGrid::kFree);   // east along y = 0
  g.fill_rect_m(9.5, -0.5, 10.5, 2.5, common::OccupancyGrid::kFree);    // north at x = 10
  g.fill_rect_m(9.5, 1.5, 21.0, 2.5, common::OccupancyGrid::kFree);     // east along y = 2
  CostMapConfig mc;
  mc.robot_half_width_m = 0.2;
  const CostMap map(g, mc);
  SmoothingConfig c;
  c.r_min_m = 3.0;
  const std::vector<Waypoint> in = {wp(0, 0), wp(10, 0), wp(10, 2), wp(20, 2)};
  const RepairResult r = repair_for_smoothing(map, in, c);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("no room to turn with R_min 3.00 m between ("), std::string::npos)
      << r.reason;
}

}  // namespace
}  // namespace orchard::planner
