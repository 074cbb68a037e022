// A whole-field coverage plan on the grid the mapper made of the default (small) world's
// mapping drive (tests/data/default_world: the mapped grid as orchard-mapper wrote it, with
// its imperfections, and the world's field file), with the shipped config/planner.yaml.
// Coverage degrades rather than fails: every lane that can be reached is covered, and every
// lane left out carries its reason.
#include <gtest/gtest.h>

#include <deque>
#include <set>

#include "planner/app/planner_config.hpp"
#include "planner/core/planner.hpp"
#include "planner/io/field_io.hpp"
#include "planner/io/grid_io.hpp"

namespace orchard::planner {
namespace {

const std::string kData = ORCHARD_PLANNER_FIXTURES "/default_world";

// Cells a point robot reaches from `start` on the inflated map (4-connected flood fill): an
// independent notion of "reachable", without turning radii.
std::vector<uint8_t> reachable_cells(const CostMap& map, const Eigen::Vector2d& start) {
  std::vector<uint8_t> seen(static_cast<std::size_t>(map.width()) * map.height(), 0);
  const auto s = map.grid().world_to_cell(start.x(), start.y());
  if (!s || map.is_blocked(s->x(), s->y())) return seen;
  std::deque<Eigen::Vector2i> q{*s};
  seen[map.grid().index(s->x(), s->y())] = 1;
  while (!q.empty()) {
    const Eigen::Vector2i c = q.front();
    q.pop_front();
    for (const Eigen::Vector2i& d : {Eigen::Vector2i(1, 0), Eigen::Vector2i(-1, 0), Eigen::Vector2i(0, 1), Eigen::Vector2i(0, -1)}) {
      const Eigen::Vector2i n = c + d;
      if (map.is_blocked(n.x(), n.y())) continue;
      auto& v = seen[map.grid().index(n.x(), n.y())];
      if (v == 0) {
        v = 1;
        q.push_back(n);
      }
    }
  }
  return seen;
}

// A lane is plainly drivable when its whole centreline is free and lies in the start's
// connected free space.
bool plainly_drivable(const CostMap& map, const std::vector<uint8_t>& reach, const Lane& lane) {
  for (std::size_t i = 0; i + 1 < lane.points_m.size(); ++i) {
    const Eigen::Vector2d a = lane.points_m[i], b = lane.points_m[i + 1];
    const int n = static_cast<int>((b - a).norm() / 0.05) + 1;
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      const auto c = map.grid().world_to_cell(p.x(), p.y());
      if (!c || !map.is_free_m(p) || reach[map.grid().index(c->x(), c->y())] == 0) return false;
    }
  }
  return true;
}

TEST(WholeField, DefaultWorldOnItsMappedGridCoversEveryReachableLane) {
  const app::AppConfig cfg = app::load_app_config(ORCHARD_CONFIG_DIR "/planner.yaml");
  const common::OccupancyGrid grid = io::load_grid(kData + "/grid.yaml");
  const FieldLayout field = make_field_layout(io::read_field_yaml(kData + "/field.yaml").rows, cfg.planner.field);
  Planner planner(grid, cfg.planner);
  // The mapping drive's start (route.csv, first sample), where the mission starts the robot.
  const Pose2 start{ORCHARD_FIXTURE_START_X, ORCHARD_FIXTURE_START_Y, ORCHARD_FIXTURE_START_YAW};
  const PlanResult r = planner.plan_coverage(field, {.start = start});
  ASSERT_TRUE(r.ok) << r.reason;
  const int n = static_cast<int>(field.lanes.size());
  EXPECT_EQ(r.stats.lanes_requested, n);
  EXPECT_EQ(r.stats.lanes_covered + static_cast<int>(r.stats.skipped.size()), n);
  std::set<int> covered(r.lane_order.begin(), r.lane_order.end());
  EXPECT_EQ(static_cast<int>(covered.size()), r.stats.lanes_covered);
  for (const LaneSkip& k : r.stats.skipped) {
    EXPECT_FALSE(k.reason.empty()) << "lane " << k.lane;
    EXPECT_EQ(covered.count(k.lane), 0u);
  }
  // Every plainly drivable lane is covered: its row samples run along its centreline.
  const auto reach = reachable_cells(planner.cost_map(), {start.x_m, start.y_m});
  int drivable = 0;
  for (const Lane& lane : field.lanes) {
    if (!plainly_drivable(planner.cost_map(), reach, lane)) continue;
    ++drivable;
    EXPECT_EQ(covered.count(lane.index), 1u) << "lane " << lane.index << " is drivable but was left out";
  }
  // The mapping drive (the default inspection loop) saw only part of the field: the unseen
  // lanes are unknown cells, which are obstacles to the planner, and are skipped for that.
  EXPECT_GE(drivable, 2);  // the fixture holds mapped lanes, not an empty map
  EXPECT_GE(r.stats.lanes_covered, drivable);
  // The route is collision-free on the mapped grid and within the turning radius.
  for (const auto& p : r.path.samples()) {
    ASSERT_TRUE(planner.cost_map().footprint_free(p.x_m, p.y_m, p.yaw_rad)) << p.x_m << ", " << p.y_m;
  }
  EXPECT_LE(r.stats.max_abs_curvature_radpm, 1.0 / cfg.planner.smoothing.r_min_m * (1 + 1e-3));
  EXPECT_FALSE(common::validate_path(r.path).has_value());
  std::printf("whole field on the mapped grid: %d of %d lanes, %zu skipped, turns %s, %.1f m\n",
              r.stats.lanes_covered, n, r.stats.skipped.size(), turn_summary(r.stats).c_str(), r.stats.length_m);
  for (const LaneSkip& k : r.stats.skipped) std::printf("  lane %d skipped: %s\n", k.lane, k.reason.c_str());
}

}  // namespace
}  // namespace orchard::planner
