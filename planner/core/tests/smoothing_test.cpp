#include "planner/core/smoothing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orchard::planner {
namespace {

using common::SegmentKind;

std::vector<Waypoint> zigzag() {
  return {{{0, 0}, SegmentKind::kTransit}, {{10, 0}, SegmentKind::kTransit}, {{14, 6}, SegmentKind::kTransit},
          {{6, 12}, SegmentKind::kHeadlandTurn}, {{6, 20}, SegmentKind::kRow}, {{6, 25}, SegmentKind::kRow}};
}

TEST(Smoothing, CurvatureBoundedContinuousAndSampledAtDs) {
  SmoothingConfig c;
  c.r_min_m = 1.5;
  c.ds_m = 0.05;
  const SmoothResult r = smooth_polyline(zigzag(), c);
  ASSERT_TRUE(r.ok) << r.reason;
  const auto s = sample_primitives(r.primitives, c.ds_m);
  ASSERT_GT(s.size(), 100u);
  double max_jump = 0.0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double ds = s[i].s_m - s[i - 1].s_m;
    ASSERT_GT(ds, 0.0);
    ASSERT_LE(ds, c.ds_m + 1e-9);
    EXPECT_NEAR(std::hypot(s[i].x_m - s[i - 1].x_m, s[i].y_m - s[i - 1].y_m), ds, 2e-4);
    EXPECT_LE(std::abs(s[i].curvature_radpm), 1.0 / c.r_min_m * (1 + 1e-6));
    max_jump = std::max(max_jump, std::abs(s[i].curvature_radpm - s[i - 1].curvature_radpm));
    // Yaw agrees with the direction of travel (chord) within the curvature over ds.
    const double chord = std::atan2(s[i].y_m - s[i - 1].y_m, s[i].x_m - s[i - 1].x_m);
    EXPECT_NEAR(std::remainder(chord - 0.5 * (s[i].yaw_rad + s[i - 1].yaw_rad), 2 * M_PI), 0.0, 2e-3);
  }
  // Continuous curvature: no jump larger than a few times kappa_max over one ds.
  EXPECT_LT(max_jump, 0.25 / c.r_min_m);
  EXPECT_NEAR(s.back().x_m, 6.0, 1e-9);
  EXPECT_NEAR(s.back().y_m, 25.0, 1e-9);
}

TEST(Smoothing, CurvatureZeroWhereCurvesMeetStraights) {
  SmoothingConfig c;
  c.r_min_m = 1.0;
  const SmoothResult r = smooth_polyline(zigzag(), c);
  ASSERT_TRUE(r.ok);
  for (std::size_t i = 0; i + 1 < r.primitives.size(); ++i) {
    const Primitive& a = r.primitives[i];
    const Primitive& b = r.primitives[i + 1];
    if (a.is_curve && !b.is_curve) {
      EXPECT_NEAR(a.curve.curvature(1.0), 0.0, 1e-9);
    }
    if (!a.is_curve && b.is_curve) {
      EXPECT_NEAR(b.curve.curvature(0.0), 0.0, 1e-9);
    }
    if (a.is_curve && b.is_curve) {
      EXPECT_NEAR(a.curve.curvature(1.0), b.curve.curvature(0.0), 1e-9);
    }
  }
}

TEST(Smoothing, CornerKindIsTheStrongerOfItsSegments) {
  SmoothingConfig c;
  const SmoothResult r = smooth_polyline(zigzag(), c);
  ASSERT_TRUE(r.ok);
  int turns = 0;
  for (const auto& p : r.primitives) turns += p.is_curve && p.kind == SegmentKind::kHeadlandTurn;
  EXPECT_EQ(turns, 2);  // the corner at (6,12) joins transit and headland; (6,20) is straight
}

TEST(Smoothing, TooShortSegmentGivesReason) {
  SmoothingConfig c;
  c.r_min_m = 3.0;
  const std::vector<Waypoint> w = {{{0, 0}}, {{10, 0}}, {{10, 1}}, {{20, 1}}};
  const SmoothResult r = smooth_polyline(w, c);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("(10.00, 0.00)"), std::string::npos) << r.reason;
  // The sharp comb keeps it.
  EXPECT_TRUE(sharp_polyline(w).ok);
}

TEST(Smoothing, SimplifyDropsRepeatsAndCollinear) {
  const std::vector<Waypoint> w = {{{0, 0}}, {{0, 0}}, {{1, 0}}, {{2, 0}}, {{2, 3}}};
  const auto s = simplify_polyline(w);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[1].p_m, Eigen::Vector2d(2, 0));
}

TEST(Smoothing, CollisionIsFound) {
  common::OccupancyGrid g(100, 100, 0.1, 0.0, 0.0, common::OccupancyGrid::kFree);
  g.fill_rect_m(4.8, 4.8, 5.2, 5.2, common::OccupancyGrid::kOccupied);
  const CostMap m(g, CostMapConfig{});
  const SmoothResult r = sharp_polyline({{{1, 5}}, {{9, 5}}});
  const auto s = sample_primitives(r.primitives, 0.05);
  const auto hit = first_collision(m, s);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(s[*hit].x_m, 4.8 - 0.5, 0.06);  // the front of the 1 m robot touches first
  EXPECT_FALSE(first_collision(m, sample_primitives(sharp_polyline({{{1, 2}}, {{9, 2}}}).primitives, 0.05)));
}

}  // namespace
}  // namespace orchard::planner
