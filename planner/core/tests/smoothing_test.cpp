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

// A polyline that reverses direction at (20, 4) (as an A* detour rejoining a lane behind
// itself can): the strict smoother refuses it; the fallback keeps that corner sharp, smooths
// the other two, and the route is whole, continuous, collision-free on the grid and within
// 1/R_min wherever it is curved.
std::vector<Waypoint> reversing() {
  return {{{2, 2}}, {{12, 2}}, {{12, 6}}, {{22, 6}}, {{17, 6}}, {{17, 14}}};
}

TEST(Smoothing, ReversingCornerFailsStrictlyAndStaysSharpInTheFallback) {
  SmoothingConfig c;  // R_min 0.9 m, sharpness bound 4 / m^2
  const SmoothResult strict = smooth_polyline(reversing(), c);
  EXPECT_FALSE(strict.ok);
  EXPECT_NE(strict.reason.find("(22.00, 6.00) reverses direction"), std::string::npos) << strict.reason;

  const SmoothResult r = smooth_polyline(reversing(), c, CornerFallback::kSharp);
  ASSERT_TRUE(r.ok) << r.reason;
  ASSERT_EQ(r.sharp_corners_m.size(), 1u);
  EXPECT_EQ(r.sharp_corners_m[0], Eigen::Vector2d(22, 6));
  int curves = 0;
  for (const Primitive& p : r.primitives) curves += p.is_curve;
  EXPECT_EQ(curves, 6);  // three smoothed corners, two Bezier pieces each

  // Free space: a 24 x 16 m grid with walls that leave the polyline 1 m of clearance.
  common::OccupancyGrid g(240, 160, 0.1, 0.0, 0.0, common::OccupancyGrid::kFree);
  g.fill_rect_m(0.0, 3.6, 10.0, 4.4, common::OccupancyGrid::kOccupied);   // between the first two legs
  g.fill_rect_m(0.0, 0.0, 24.0, 0.5, common::OccupancyGrid::kOccupied);   // south wall
  g.fill_rect_m(19.0, 8.0, 24.0, 16.0, common::OccupancyGrid::kOccupied); // north-east block
  g.fill_rect_m(0.0, 8.0, 15.0, 16.0, common::OccupancyGrid::kOccupied);  // north-west block
  const CostMap map(g, CostMapConfig{});
  const auto samples = sample_primitives(r.primitives, c.ds_m);
  EXPECT_FALSE(first_collision(map, samples).has_value());
  // The independent check: the 1 m x 0.7 m footprint of every sample against the raw grid.
  for (const auto& p : samples) {
    for (double a = -0.5; a <= 0.5; a += 0.05) {
      for (double b = -0.35; b <= 0.35; b += 0.05) {
        const auto cell = g.world_to_cell(p.x_m + a * std::cos(p.yaw_rad) - b * std::sin(p.yaw_rad),
                                          p.y_m + a * std::sin(p.yaw_rad) + b * std::cos(p.yaw_rad));
        ASSERT_TRUE(cell && g.at(cell->x(), cell->y()) == common::OccupancyGrid::kFree) << p.x_m << ", " << p.y_m;
      }
    }
  }
  // Continuous from the first point to the last, through the sharp corner; arc length equals
  // the polyline's minus what the corners cut (less than the polyline, more than its chords).
  ASSERT_GT(samples.size(), 100u);
  EXPECT_NEAR(samples.front().x_m, 2.0, 1e-9);
  EXPECT_NEAR(samples.back().x_m, 17.0, 1e-9);
  EXPECT_NEAR(samples.back().y_m, 14.0, 1e-9);
  double nearest_corner = 1e9;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& p = samples[i];
    nearest_corner = std::min(nearest_corner, std::hypot(p.x_m - 22.0, p.y_m - 6.0));
    // Within the curvature bound where smoothed (and 0 on the straights).
    EXPECT_LE(std::abs(p.curvature_radpm), 1.0 / c.r_min_m * (1 + 1e-6)) << i;
    if (i == 0) continue;
    const double ds = p.s_m - samples[i - 1].s_m;
    ASSERT_GT(ds, 0.0);
    ASSERT_LE(ds, c.ds_m + 1e-9);
    EXPECT_LE(std::hypot(p.x_m - samples[i - 1].x_m, p.y_m - samples[i - 1].y_m), ds + 1e-9);
  }
  EXPECT_LT(nearest_corner, c.ds_m);  // the path goes to the sharp corner itself
  const double polyline_m = 10 + 4 + 10 + 5 + 8;
  EXPECT_LT(samples.back().s_m, polyline_m);
  EXPECT_GT(samples.back().s_m, polyline_m - 3 * 2 * corner_tangent_m(M_PI / 2, c));
  // The peak curvature of the smoothed corners by formula (Yang & Sukkarieh: the peak, at the
  // junction, is inversely proportional to the tangent length): 1/R_min at the curvature-only
  // tangent, scaled down where the sharpness bound asks for a longer one.
  SmoothingConfig curvature_only = c;
  curvature_only.max_sharpness_radpm2 = 0.0;
  const double expected_peak = (1.0 / c.r_min_m) * corner_tangent_m(M_PI / 2, curvature_only) /
                               corner_tangent_m(M_PI / 2, c) / (1.0 + 1e-6);
  double peak = 0.0;
  for (const auto& p : samples) peak = std::max(peak, std::abs(p.curvature_radpm));
  EXPECT_LE(peak, expected_peak * (1 + 1e-6));
  EXPECT_GT(peak, 0.98 * expected_peak);
}

TEST(Smoothing, TooShortSegmentStaysSharpInTheFallback) {
  SmoothingConfig c;
  c.r_min_m = 3.0;
  const std::vector<Waypoint> w = {{{0, 0}}, {{10, 0}}, {{10, 1}}, {{20, 1}}};
  const SmoothResult r = smooth_polyline(w, c, CornerFallback::kSharp);
  ASSERT_TRUE(r.ok) << r.reason;
  // Both 90-degree corners need the same tangent, far more than the 1 m between them: the
  // first goes sharp, and the second alone still does not fit, so it goes too.
  ASSERT_EQ(r.sharp_corners_m.size(), 2u);
  for (const Primitive& p : r.primitives) EXPECT_FALSE(p.is_curve);
  // A corner that fits once its neighbour is sharp is smoothed.
  const std::vector<Waypoint> w2 = {{{0, 0}}, {{10, 0}}, {{10, 2}}, {{30, 2}}, {{30, 20}}};
  c.r_min_m = 0.9;
  const double d = corner_tangent_m(M_PI / 2, c);
  ASSERT_GT(2 * d, 2.0);
  ASSERT_LT(d, 2.0);
  const SmoothResult r2 = smooth_polyline(w2, c, CornerFallback::kSharp);
  ASSERT_TRUE(r2.ok) << r2.reason;
  ASSERT_EQ(r2.sharp_corners_m.size(), 1u);
  int curves = 0;
  for (const Primitive& p : r2.primitives) curves += p.is_curve;
  EXPECT_EQ(curves, 4);  // (10, 0) or (10, 2), and (30, 2) smoothed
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
