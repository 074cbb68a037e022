#include "planner/core/headland_turn.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard::planner {
namespace {

// Free ground 30 m x 20 m around the turns below (the lanes end at x = 12).
CostMap open_field() {
  common::OccupancyGrid g(300, 200, 0.1, 0.0, 0.0, common::OccupancyGrid::kFree);
  return CostMap(g, CostMapConfig{});
}

TurnEnds ends_with_lateral(double lateral_m, double entry_depth_offset_m = 0.0) {
  TurnEnds e;
  e.exit_m = {12.0, 5.0};
  e.entry_m = {12.0 + entry_depth_offset_m, 5.0 + lateral_m};
  e.exit_dir = {1.0, 0.0};
  return e;
}

double polyline_length(const std::vector<Waypoint>& w) {
  double l = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) l += (w[i].p_m - w[i - 1].p_m).norm();
  return l;
}

TEST(HeadlandTurn, UTurnNeedsTwoNinetyDegreeTangents) {
  const SmoothingConfig c;
  const double w_min = u_turn_min_spacing_m(c);
  EXPECT_DOUBLE_EQ(w_min, 2.0 * corner_tangent_m(M_PI / 2.0, c));
  // A curvature-bounded quarter turn needs at least R_min of tangent on each side.
  EXPECT_GE(w_min, 2.0 * c.r_min_m);
  EXPECT_FALSE(make_u_turn(ends_with_lateral(w_min - 0.01), c).has_value());
  EXPECT_TRUE(make_u_turn(ends_with_lateral(w_min), c).has_value());
}

TEST(HeadlandTurn, UTurnCrossesSquareBeyondTheFurtherLaneEnd) {
  const SmoothingConfig c;
  const double d90 = corner_tangent_m(M_PI / 2.0, c);
  for (const double offset : {0.0, 0.8, -0.5}) {
    const TurnEnds e = ends_with_lateral(3.0, offset);
    const auto t = make_u_turn(e, c);
    ASSERT_TRUE(t.has_value()) << offset;
    ASSERT_EQ(t->waypoints.size(), 4u);
    EXPECT_EQ(t->shape, TurnShape::kUTurn);
    const auto& w = t->waypoints;
    EXPECT_TRUE(w.front().p_m.isApprox(e.exit_m));
    EXPECT_TRUE(w.back().p_m.isApprox(e.entry_m));
    // The crossing is perpendicular to the lanes, d90 beyond the further of the two ends.
    const double level = std::max(e.exit_m.x(), e.entry_m.x()) + d90;
    EXPECT_NEAR(w[1].p_m.x(), level, 1e-9);
    EXPECT_NEAR(w[2].p_m.x(), level, 1e-9);
    EXPECT_NEAR(w[1].p_m.y(), e.exit_m.y(), 1e-9);
    EXPECT_NEAR(w[2].p_m.y(), e.entry_m.y(), 1e-9);
    for (const auto& p : w) EXPECT_EQ(p.kind, common::SegmentKind::kHeadlandTurn);
    EXPECT_NEAR(t->length_m, polyline_length(w), 1e-9);
  }
}

TEST(HeadlandTurn, SmoothedUTurnIsNoShorterThanDubins) {
  // Dubins (1957): the shortest forward path with curvature <= 1/R between opposite headings
  // a lateral w >= 2R apart is two quarter circles and a straight: pi R + w - 2R. A smoothed
  // turn cuts the polyline's corners, so it is no longer than the polyline either.
  const SmoothingConfig c;
  const CostMap map = open_field();
  for (const double w : {u_turn_min_spacing_m(c), 3.0, 4.5}) {
    const TurnEnds e = ends_with_lateral(w);
    auto t = make_u_turn(e, c);
    ASSERT_TRUE(t);
    const double polyline = t->length_m;
    const auto reason = check_turn(map, e, *t, c);
    ASSERT_FALSE(reason.has_value()) << *reason;
    EXPECT_GE(t->length_m, M_PI * c.r_min_m + w - 2.0 * c.r_min_m - 1e-6) << w;
    EXPECT_LT(t->length_m, polyline) << w;
  }
}

TEST(HeadlandTurn, NarrowLanesGetBulbsThatSwingOutAndFit) {
  const SmoothingConfig c;
  // Between the bulb's own minimum (~2 m: corners of more than 90 deg need long tangents) and
  // the U-turn's.
  const double w = u_turn_min_spacing_m(c) - 0.5;
  const TurnEnds e = ends_with_lateral(w);
  ASSERT_FALSE(make_u_turn(e, c).has_value());
  auto bulbs = make_bulb_turns(e, c, 4);
  ASSERT_FALSE(bulbs.empty());
  EXPECT_LE(bulbs.size(), 4u);
  for (std::size_t i = 1; i < bulbs.size(); ++i) {
    EXPECT_GE(bulbs[i].length_m, bulbs[i - 1].length_m);  // shortest first
  }
  const CostMap map = open_field();
  for (TurnCandidate& b : bulbs) {
    EXPECT_EQ(b.shape, TurnShape::kBulb);
    ASSERT_EQ(b.waypoints.size(), 6u);
    EXPECT_NEAR(b.length_m, polyline_length(b.waypoints), 1e-9);
    // Out first: away from the next lane on the way in, beyond it on the way back.
    EXPECT_LT(b.waypoints[2].p_m.y(), e.exit_m.y());
    EXPECT_GT(b.waypoints[3].p_m.y(), e.entry_m.y());
    EXPECT_NEAR(b.waypoints[2].p_m.x(), b.waypoints[3].p_m.x(), 1e-9);
    const auto reason = check_turn(map, e, b, c);
    EXPECT_FALSE(reason.has_value()) << *reason;
    // Heading turns through at least pi at curvature <= 1/R: length >= pi R.
    EXPECT_GE(b.length_m, M_PI * c.r_min_m - 1e-6);
  }
}

TEST(HeadlandTurn, ObstacleInTheHeadlandIsNamed) {
  const SmoothingConfig c;
  common::OccupancyGrid g(300, 200, 0.1, 0.0, 0.0, common::OccupancyGrid::kFree);
  g.fill_rect_m(13.0, 5.5, 15.0, 7.0, common::OccupancyGrid::kOccupied);  // on the crossing
  const CostMap map(g, CostMapConfig{});
  const TurnEnds e = ends_with_lateral(3.0);
  auto t = make_u_turn(e, c);
  ASSERT_TRUE(t);
  const auto reason = check_turn(map, e, *t, c);
  ASSERT_TRUE(reason.has_value());
  EXPECT_NE(reason->find("u_turn turn hits an obstacle near ("), std::string::npos) << *reason;
}

TEST(HeadlandTurn, SharpTurnIsTheStraightCrossing) {
  const TurnEnds e = ends_with_lateral(3.0, 0.4);
  const TurnCandidate t = make_sharp_turn(e);
  EXPECT_EQ(t.shape, TurnShape::kSharp);
  ASSERT_EQ(t.waypoints.size(), 2u);
  EXPECT_NEAR(t.length_m, std::hypot(3.0, 0.4), 1e-12);
  EXPECT_STREQ(to_string(TurnShape::kSharp), "sharp");
  EXPECT_STREQ(to_string(TurnShape::kBulb), "bulb");
  EXPECT_STREQ(to_string(TurnShape::kUTurn), "u_turn");
}

}  // namespace
}  // namespace orchard::planner
