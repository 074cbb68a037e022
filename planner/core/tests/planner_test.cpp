#include "planner/core/planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "planner/core/synthetic_vineyard.hpp"

namespace orchard::planner {
namespace {

using common::SegmentKind;

PlannerConfig paper_config() {
  PlannerConfig c;
  c.smoothing.r_min_m = 0.9;
  c.cost_map.robot_half_width_m = 0.35;
  c.cost_map.robot_length_m = 1.0;
  return c;
}

// 7 rows in a 30 m x 40 m field, lanes at x = 3, 6, ..., 24, 8 m headlands: room for a
// detour or a turn round a box the tests place in a lane or headland.
SyntheticVineyardSpec seven_rows_wide_headlands() {
  return {.width_m = 30.0, .height_m = 40.0, .rows = 7, .first_row_x_m = 4.5, .headland_m = 8.0};
}

// 9 rows 2 m apart (lanes 1.7 m wide): too close for a U-turn at R_min 0.9 m.
SyntheticVineyardSpec nine_narrow_rows() {
  return {.width_m = 30.0, .height_m = 40.0, .rows = 9, .first_row_x_m = 6.0, .spacing_m = 2.0,
          .row_width_m = 0.3, .headland_m = 9.0};
}

// 5 rows in a 20 m x 30 m field with headlands of the given depth.
SyntheticVineyardSpec five_rows_with_headlands(double headland_m) {
  return {.width_m = 20.0, .height_m = 30.0, .rows = 5, .first_row_x_m = 4.0,
          .headland_m = headland_m};
}

// The paper's robot, narrowed to fit the tight test fields.
PlannerConfig narrow_robot_config() {
  PlannerConfig c = paper_config();
  c.cost_map.robot_half_width_m = 0.3;
  c.cost_map.robot_length_m = 0.8;
  c.cost_map.inflation_margin_m = 0.05;
  return c;
}

// One coverage plan of a synthetic field: the world, the planner (and its cost map), the
// lanes and the result.
struct Coverage {
  Coverage(SyntheticVineyard w, const PlannerConfig& c, const CoverageRequest& request)
      : world(std::move(w)),
        planner(world.grid, c),
        field(make_field_layout(world.rows, c.field)),
        result(planner.plan_coverage(field, request)) {}
  SyntheticVineyard world;
  Planner planner;
  FieldLayout field;
  PlanResult result;
};

// The index of the lane whose centreline starts at x (-1: none).
int lane_at_x(const FieldLayout& f, double x) {
  for (const Lane& l : f.lanes) {
    if (std::abs(l.points_m.front().x() - x) < 0.1) return l.index;
  }
  return -1;
}

// Every sample's footprint is free in the planner's own (inflated) cost map.
void expect_footprint_free(const Planner& planner, const common::Path& p) {
  for (const auto& s : p.samples()) {
    ASSERT_TRUE(planner.cost_map().footprint_free(s.x_m, s.y_m, s.yaw_rad)) << s.x_m << ", " << s.y_m;
  }
}

// Independent collision check: points 5 cm apart over the rectangle +-half_length_m along and
// +-half_width_m across every stride-th sample, against the raw grid (not the cost map).
void expect_clear_of_raw_grid(const common::OccupancyGrid& grid, const common::Path& path,
                              double half_length_m, double half_width_m, std::size_t stride) {
  for (std::size_t i = 0; i < path.size(); i += stride) {
    const auto& p = path[i];
    for (double a = -half_length_m; a <= half_length_m; a += 0.05) {
      for (double b = -half_width_m; b <= half_width_m; b += 0.05) {
        const auto cell = grid.world_to_cell(p.x_m + a * std::cos(p.yaw_rad) - b * std::sin(p.yaw_rad),
                                             p.y_m + a * std::sin(p.yaw_rad) + b * std::cos(p.yaw_rad));
        ASSERT_TRUE(cell && grid.at(cell->x(), cell->y()) == 0) << "sample " << i;
      }
    }
  }
}

// Fraction of each lane's straight covered by row samples within 5 cm of its centreline.
void expect_every_lane_covered(const FieldLayout& f, const common::Path& p, double ext) {
  for (const Lane& lane : f.lanes) {
    const Eigen::Vector2d a = lane.points_m.front(), b = lane.points_m.back();
    const Eigen::Vector2d d = (b - a).normalized();
    const double len = (b - a).norm();
    std::set<int> metres;
    for (const auto& s : p.samples()) {
      const Eigen::Vector2d q(s.x_m, s.y_m);
      const double along = (q - a).dot(d);
      const double across = std::abs((q - a).x() * d.y() - (q - a).y() * d.x());
      if (s.kind == SegmentKind::kRow && across < 0.05 && along >= ext && along <= len - ext) {
        metres.insert(static_cast<int>(along));
      }
    }
    const int needed = static_cast<int>(len - 2 * ext) - 1;
    EXPECT_GE(static_cast<int>(metres.size()), needed) << "lane " << lane.index;
  }
}

void expect_curvature_bounded_and_continuous(const common::Path& p, double r_min,
                                             double sharpness = SmoothingConfig{}.max_sharpness_radpm2) {
  double max_jump = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_LE(std::abs(p[i].curvature_radpm), 1.0 / r_min * (1 + 1e-3)) << i;
    if (i > 0) max_jump = std::max(max_jump, std::abs(p[i].curvature_radpm - p[i - 1].curvature_radpm));
  }
  // Continuous curvature: between samples (ds = 0.05 m) it changes by at most the curvature
  // rate bound times ds, never by a jump to 1/R_min as at a G1-only joint.
  EXPECT_LE(max_jump, 1.1 * sharpness * 0.05);
  EXPECT_LT(max_jump, 0.5 / r_min);
}

TEST(Planner, Paper30x30EveryLaneCoveredSmoothlyAndCollisionFree) {
  const PlannerConfig c = paper_config();
  const Coverage run(make_paper_30x30_vineyard(), c, {.start = {1.5, 1.5, 0.0}});
  ASSERT_EQ(run.field.lanes.size(), 10u);
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.stats.lanes_covered, 10);
  EXPECT_EQ(r.stats.turn_mode, "u_turn");
  std::set<int> lanes(r.lane_order.begin(), r.lane_order.end());
  EXPECT_EQ(lanes.size(), 10u);
  expect_every_lane_covered(run.field, r.path, c.field.lane_extension_m);
  expect_curvature_bounded_and_continuous(r.path, c.smoothing.r_min_m);
  EXPECT_FALSE(validate_path(r.path).has_value());
  expect_footprint_free(run.planner, r.path);
  // Segment kinds: rows, 9 headland turns, a transit at the start.
  int turns = 0;
  for (const auto& span : r.path.segments()) turns += span.kind == SegmentKind::kHeadlandTurn;
  EXPECT_EQ(turns, 9);
  EXPECT_EQ(r.path[0].kind, SegmentKind::kTransit);
  EXPECT_DOUBLE_EQ(r.path.samples().back().speed_mps, 0.0);
}

TEST(Planner, PlainCombModeIsTheSharpBaseline) {
  const Coverage run(make_paper_30x30_vineyard(), paper_config(),
                     {.start = {2.0, 2.0, M_PI / 2}, .smooth = false});
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.stats.turn_mode, "sharp");
  EXPECT_EQ(r.stats.lanes_covered, 10);
  EXPECT_DOUBLE_EQ(r.stats.max_abs_curvature_radpm, 0.0);
  // The turnaround goes straight across: there are 90 degree heading changes.
  int sharp = 0;
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    sharp += std::abs(std::remainder(r.path[i].yaw_rad - r.path[i - 1].yaw_rad, 2 * M_PI)) > 1.5;
  }
  EXPECT_GE(sharp, 18);
}

TEST(Planner, LaneObstacleGivesCollisionFreeDetour) {
  SyntheticVineyardSpec s{
      .width_m = 24.0, .height_m = 40.0, .rows = 7, .first_row_x_m = 3.0, .headland_m = 6.0};
  s.boxes.push_back({10.2, 18.0, 10.8, 18.6});  // a 0.6 m box in the lane at x = 10.5
  PlannerConfig c = narrow_robot_config();
  c.smoothing.r_min_m = 0.5;
  const Coverage run(make_synthetic_vineyard(s), c, {.start = {1.5, 2.0, M_PI / 2}});
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.stats.detours, 1u);
  EXPECT_EQ(r.stats.lanes_covered, 8);
  expect_curvature_bounded_and_continuous(r.path, c.smoothing.r_min_m);
  expect_clear_of_raw_grid(run.world.grid, r.path, 0.4, 0.3, 3);
}

class NarrowRows : public ::testing::TestWithParam<TurnPolicy> {};

TEST_P(NarrowRows, SkipOrBulbWhenLanesAreTooCloseForAUTurn) {
  PlannerConfig c = narrow_robot_config();
  c.turn_policy = GetParam();
  ASSERT_GT(u_turn_min_spacing_m(c.smoothing), 2.0);
  const Coverage run(make_synthetic_vineyard(nine_narrow_rows()), c, {.start = {3.0, 3.0, M_PI / 2}});
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.stats.lanes_covered, 10);
  if (GetParam() == TurnPolicy::kSkip) {
    EXPECT_EQ(r.stats.turn_mode, "skip2");
  }
  if (GetParam() == TurnPolicy::kBulb) {
    EXPECT_EQ(r.stats.turn_mode, "bulb");
  }
  if (GetParam() == TurnPolicy::kAuto) {
    EXPECT_TRUE(r.stats.turn_mode == "skip2" || r.stats.turn_mode == "bulb");
  }
  expect_curvature_bounded_and_continuous(r.path, c.smoothing.r_min_m);
  expect_every_lane_covered(run.field, r.path, c.field.lane_extension_m);
}

INSTANTIATE_TEST_SUITE_P(Policies, NarrowRows, ::testing::Values(TurnPolicy::kAuto, TurnPolicy::kSkip, TurnPolicy::kBulb));

TEST(Planner, AutoPicksTheShorterOfSkipAndBulb) {
  const auto v = make_synthetic_vineyard(nine_narrow_rows());
  double len[3];
  const TurnPolicy policies[3] = {TurnPolicy::kAuto, TurnPolicy::kSkip, TurnPolicy::kBulb};
  for (int i = 0; i < 3; ++i) {
    PlannerConfig c = paper_config();
    c.cost_map.robot_half_width_m = 0.3;
    c.cost_map.robot_length_m = 0.8;
    c.turn_policy = policies[i];
    Planner planner(v.grid, c);
    const PlanResult r = planner.plan_coverage(make_field_layout(v.rows, c.field), {.start = {3.0, 3.0, M_PI / 2}});
    ASSERT_TRUE(r.ok) << r.reason;
    len[i] = r.stats.length_m;
  }
  EXPECT_NEAR(len[0], std::min(len[1], len[2]), 0.5);
}

// Headlands too shallow for a U-turn or a bulb past the lane ends: every turn becomes an A*
// detour that starts turning before the lane end, and every lane is still covered.
TEST(Planner, ShallowHeadlandTurnsBecomeDetours) {
  const Coverage run(make_synthetic_vineyard(five_rows_with_headlands(1.6)), paper_config(),
                     {.start = {2.0, 10.0, M_PI / 2}});
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.stats.lanes_covered, 6);
  EXPECT_TRUE(r.stats.skipped.empty());
  ASSERT_EQ(r.stats.turn_shapes.size(), 5u);
  for (const auto& shape : r.stats.turn_shapes) EXPECT_EQ(shape, "detour");
  expect_footprint_free(run.planner, r.path);
  expect_curvature_bounded_and_continuous(r.path, run.planner.config().smoothing.r_min_m);
}

// Shallower still, no turn of any kind fits: one lane is covered, every other lane is
// listed with the reason, and the route is still returned.
TEST(Planner, NoTurnFitsCoversOneLaneAndSaysWhyTheRestAreSkipped) {
  PlannerConfig c = paper_config();
  c.field.lane_extension_m = 0.3;
  const Coverage run(make_synthetic_vineyard(five_rows_with_headlands(1.4)), c, {.start = {2.0, 10.0, M_PI / 2}});
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.stats.lanes_covered, 1);
  EXPECT_EQ(r.stats.lanes_requested, 6);
  ASSERT_EQ(r.stats.skipped.size(), 5u);
  std::set<int> all{r.lane_order[0]};
  for (const LaneSkip& k : r.stats.skipped) {
    all.insert(k.lane);
    EXPECT_NE(k.reason.find("turn from lane"), std::string::npos) << k.reason;
    EXPECT_NE(k.reason.find("A* detour"), std::string::npos) << k.reason;
  }
  EXPECT_EQ(all.size(), 6u);  // every lane is either covered or explained
  EXPECT_FALSE(validate_path(r.path).has_value());
  // Shallower again, not even the first lane's ends are drivable: a failure with reasons.
  const Coverage none(make_synthetic_vineyard(five_rows_with_headlands(1.0)), c, {.start = {2.0, 10.0, M_PI / 2}});
  const PlanResult& n = none.result;
  EXPECT_FALSE(n.ok);
  EXPECT_NE(n.reason.find("no lane can be covered; lane 0: "), std::string::npos) << n.reason;
  EXPECT_EQ(n.stats.skipped.size(), 6u);
}

// A box in the headland where the lanes at x = 9 and 12 turn: the route goes round it (a lane
// skip or a detour) and still covers every lane, collision-free.
TEST(Planner, BlockedHeadlandTurnDegradesToAnotherWayRound) {
  SyntheticVineyardSpec s = seven_rows_wide_headlands();
  s.boxes.push_back({10.0, 33.3, 11.0, 34.3});  // top headland between the lanes at x = 9 and x = 12
  const PlannerConfig c = paper_config();
  const Coverage run(make_synthetic_vineyard(s), c, {.start = {1.5, 2.0, M_PI / 2}});
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_EQ(r.stats.lanes_covered, 8);
  EXPECT_TRUE(r.stats.skipped.empty());
  expect_every_lane_covered(run.field, r.path, c.field.lane_extension_m);
  expect_curvature_bounded_and_continuous(r.path, c.smoothing.r_min_m);
  expect_footprint_free(run.planner, r.path);
  // Not the plain adjacent order with U-turns only.
  const bool plain = r.stats.turn_mode == "u_turn" && std::is_sorted(r.lane_order.begin(), r.lane_order.end());
  EXPECT_FALSE(plain) << r.stats.turn_mode;
}

// A lane walled off at both ends cannot be reached: it is skipped with the reason, every
// other lane is covered.
TEST(Planner, UnreachableLaneIsSkippedWithTheReason) {
  SyntheticVineyardSpec s = seven_rows_wide_headlands();
  s.boxes.push_back({13.5, 6.5, 16.5, 7.5});    // across the lane at x = 15 below the rows
  s.boxes.push_back({13.5, 32.5, 16.5, 33.5});  // and above them
  const Coverage run(make_synthetic_vineyard(s), paper_config(), {.start = {1.5, 2.0, M_PI / 2}});
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  const int walled = lane_at_x(run.field, 15.0);
  ASSERT_GE(walled, 0);
  ASSERT_EQ(r.stats.skipped.size(), 1u);
  EXPECT_EQ(r.stats.skipped[0].lane, walled);
  EXPECT_NE(r.stats.skipped[0].reason.find("blocked"), std::string::npos) << r.stats.skipped[0].reason;
  EXPECT_EQ(r.stats.lanes_covered, 7);
  EXPECT_EQ(std::count(r.lane_order.begin(), r.lane_order.end(), walled), 0);
  expect_footprint_free(run.planner, r.path);
}

// Clutter at a lane's mouth (a box just inside the rows' start, off the lane's centreline,
// leaving a passage beside it): too near the end for an in-lane detour, so the lane is
// entered / left where it is free and the turn threads past the box. The lane is covered
// minus the blocked stretch, and that is reported; with max_lane_trim_m = 0 it is skipped.
TEST(Planner, LaneBlockedNearItsEndIsCoveredMinusTheBlockedPart) {
  SyntheticVineyardSpec s = seven_rows_wide_headlands();
  s.boxes.push_back({14.4, 8.6, 15.0, 9.2});  // in the lane at x = 15, 1.4 m inside its start
  const PlannerConfig c = paper_config();
  const Coverage run(make_synthetic_vineyard(s), c, {.start = {1.5, 2.0, M_PI / 2}});
  const int lane15 = lane_at_x(run.field, 15.0);
  ASSERT_GE(lane15, 0);
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  for (const LaneSkip& k : r.stats.skipped) ADD_FAILURE() << "lane " << k.lane << ": " << k.reason;
  EXPECT_EQ(r.stats.lanes_covered, 8);
  ASSERT_EQ(r.stats.lane_coverage.size(), 8u);
  const Lane& lane = run.field.lanes[lane15];
  const double lane_start_y = std::min(lane.points_m.front().y(), lane.points_m.back().y());
  const double lane_length = std::abs(lane.points_m.back().y() - lane.points_m.front().y());
  for (const LaneCoverage& lc : r.stats.lane_coverage) {
    EXPECT_NEAR(lc.length_m, lane_length, 1e-6);
    EXPECT_NEAR(lc.covered_m + lc.uncovered_m, lc.length_m, 1e-9);
    if (lc.lane != lane15) {
      EXPECT_NEAR(lc.uncovered_m, 0.0, 1e-9) << "lane " << lc.lane;
      continue;
    }
    // The blocked stretch ends where the box's inflation (half-width + margin) leaves the
    // centreline; the lane is entered a detour margin and a straight lead (3 R_min) beyond it.
    const double inflation = c.cost_map.robot_half_width_m + c.cost_map.inflation_margin_m;
    const double expected = 9.2 + inflation + c.detour_margin_m + 3.0 * c.smoothing.r_min_m - lane_start_y;
    EXPECT_NEAR(lc.uncovered_m, expected, 0.15);
    // Independently from the path: the row samples on the lane's centreline start there.
    double first_y = 1e9;
    for (const auto& p : r.path.samples()) {
      if (p.kind == SegmentKind::kRow && std::abs(p.x_m - 15.0) < 0.02) first_y = std::min(first_y, p.y_m);
    }
    EXPECT_NEAR(first_y - lane_start_y, lc.uncovered_m, 0.5);
    EXPECT_GT(first_y, 9.2 + inflation);
  }
  EXPECT_NE(turn_summary(r.stats).find("1 lane trimmed"), std::string::npos) << turn_summary(r.stats);
  expect_curvature_bounded_and_continuous(r.path, c.smoothing.r_min_m);
  expect_clear_of_raw_grid(run.world.grid, r.path, 0.5, 0.35, 2);
  PlannerConfig strict = c;
  strict.max_lane_trim_m = 0.0;
  Planner no_trim(run.world.grid, strict);
  const PlanResult skipped = no_trim.plan_coverage(run.field, {.start = {1.5, 2.0, M_PI / 2}});
  ASSERT_TRUE(skipped.ok) << skipped.reason;
  ASSERT_EQ(skipped.stats.skipped.size(), 1u);
  EXPECT_EQ(skipped.stats.skipped[0].lane, lane15);
  EXPECT_NE(skipped.stats.skipped[0].reason.find("too close to its end"), std::string::npos) << skipped.stats.skipped[0].reason;
}

// A lane blocked right across in its middle: the only "detour" runs back out of the lane and
// round through the headland, which would reverse on the lane. The lane is skipped with the
// reason, and the route has no corner the smoother had to leave sharp.
TEST(Planner, LaneBlockedAcrossIsSkippedNotDetouredRoundTheField) {
  SyntheticVineyardSpec s = seven_rows_wide_headlands();
  s.boxes.push_back({13.5, 19.5, 16.5, 20.5});  // across the lane at x = 15, mid-row
  const Coverage run(make_synthetic_vineyard(s), paper_config(), {.start = {1.5, 2.0, M_PI / 2}});
  const PlanResult& r = run.result;
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.stats.skipped.size(), 1u);
  EXPECT_NE(r.stats.skipped[0].reason.find("blocked across"), std::string::npos) << r.stats.skipped[0].reason;
  EXPECT_EQ(r.stats.lanes_covered, 7);
  EXPECT_TRUE(r.stats.sharp_corners_m.empty());
  // No reversal anywhere: consecutive samples never turn by more than 90 degrees.
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    ASSERT_LT(std::abs(std::remainder(r.path[i].yaw_rad - r.path[i - 1].yaw_rad, 2 * M_PI)), M_PI / 2) << i;
  }
}

TEST(Planner, BadInputsGiveClearReasons) {
  const auto v = make_paper_30x30_vineyard();
  Planner planner(v.grid, paper_config());
  const FieldLayout f = make_field_layout(v.rows, planner.config().field);
  auto reason = [&](Pose2 start) { return planner.plan_coverage(f, {.start = start}).reason; };
  EXPECT_NE(reason({3.5, 10.5, 0.0}).find("inside an obstacle"), std::string::npos);
  EXPECT_NE(reason({-3.0, 10.0, 0.0}).find("outside the map"), std::string::npos);
  // Rows beyond the map.
  std::vector<Row> far = v.rows;
  for (auto& r : far) for (auto& p : r.points_m) p.x() += 20.0;
  const PlanResult out = planner.plan_coverage(make_field_layout(far), {.start = {1.5, 1.5, 0.0}});
  const auto outside = std::count_if(out.stats.skipped.begin(), out.stats.skipped.end(), [](const LaneSkip& k) {
    return k.reason.find("do not fit the map") != std::string::npos;
  });
  EXPECT_GE(outside, 1);
  for (auto& r : far) for (auto& p : r.points_m) p.x() += 40.0;  // every row beyond the map
  const PlanResult none = planner.plan_coverage(make_field_layout(far), {.start = {1.5, 1.5, 0.0}});
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.reason.find("no lane can be covered"), std::string::npos) << none.reason;
  EXPECT_NE(none.reason.find("do not fit the map"), std::string::npos) << none.reason;
  EXPECT_NE(planner.plan_coverage(f, {.start = {1.5, 1.5, 0.0}, .first_lane = 4, .last_lane = 40}).reason.find("lane range"), std::string::npos);
}

TEST(Planner, GoalModeReachesGoalAndReportsUnreachable) {
  common::OccupancyGrid g(200, 120, 0.1, 0.0, 0.0, 0);
  g.fill_rect_m(8.0, 0.0, 9.0, 9.0, 100);           // a wall with a gap at the top
  g.fill_rect_m(14.0, 4.0, 19.0, 4.4, 100);          // a closed box around (16.5, 6)
  g.fill_rect_m(14.0, 8.0, 19.0, 8.4, 100);
  g.fill_rect_m(14.0, 4.0, 14.4, 8.4, 100);
  g.fill_rect_m(18.6, 4.0, 19.0, 8.4, 100);
  PlannerConfig c = paper_config();
  Planner planner(g, c);
  const PlanResult r = planner.plan_goal({.start = {2.0, 2.0, 0.0}, .goal = {12.0, 2.0, -M_PI / 2}});
  ASSERT_TRUE(r.ok) << r.reason;
  EXPECT_NEAR(r.path.samples().back().x_m, 12.0, 1e-9);
  EXPECT_NEAR(r.path.samples().back().y_m, 2.0, 1e-9);
  EXPECT_GT(r.stats.length_m, 18.5);  // around the wall top (straight line: 10 m)
  expect_curvature_bounded_and_continuous(r.path, c.smoothing.r_min_m);
  EXPECT_EQ(r.path[0].kind, SegmentKind::kTransit);
  const PlanResult u = planner.plan_goal({.start = {2.0, 2.0, 0.0}, .goal = {16.5, 6.2, 0.0}});
  EXPECT_FALSE(u.ok);
  EXPECT_NE(u.reason.find("unreachable"), std::string::npos) << u.reason;
  const PlanResult o = planner.plan_goal({.start = {2.0, 2.0, 0.0}, .goal = {8.5, 2.0, 0.0}});
  EXPECT_NE(o.reason.find("goal"), std::string::npos) << o.reason;
}

TEST(Planner, SkipOrder) {
  EXPECT_EQ(skip_order(0, 5, 1), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(skip_order(0, 5, 2), (std::vector<int>{0, 2, 4, 1, 3, 5}));
  EXPECT_EQ(skip_order(2, 8, 3), (std::vector<int>{2, 5, 8, 3, 6, 4, 7}));
}

}  // namespace
}  // namespace orchard::planner
