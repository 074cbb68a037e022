#include "tools/sim/test_paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/angles.hpp"

using namespace orchard::sim;
using orchard::common::SegmentKind;

TEST(TestPaths, SmoothUTurnJoinsTheRowsWithContinuousCurvature) {
  TwoRowConfig c;
  const orchard::common::Path p = make_smooth_path(c);
  EXPECT_FALSE(orchard::common::validate_path(p).has_value());
  const auto& last = p.samples().back();
  EXPECT_NEAR(last.x_m, 0.0, 1e-9);
  EXPECT_NEAR(last.y_m, 3.0, 1e-9);
  const auto spans = p.segments();
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_EQ(spans[1].kind, SegmentKind::kHeadlandTurn);
  // The turn ends where the second row starts, heading west, no gap.
  const auto& turn_end = p[spans[1].last + 1];
  EXPECT_NEAR(turn_end.x_m, 20.0, 2e-3);
  EXPECT_NEAR(turn_end.y_m, 3.0, 2e-3);
  // Curvature continuous: small steps everywhere; the recorded yaw matches the geometry.
  double max_k = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    EXPECT_LT(std::abs(p[i].curvature_radpm - p[i - 1].curvature_radpm), 0.05) << i;
    max_k = std::max(max_k, std::abs(p[i].curvature_radpm));
    const double chord_yaw = std::atan2(p[i].y_m - p[i - 1].y_m, p[i].x_m - p[i - 1].x_m);
    const double mid_yaw = p[i - 1].yaw_rad + 0.5 * orchard::common::angle_diff(p[i].yaw_rad, p[i - 1].yaw_rad);
    EXPECT_LT(std::abs(orchard::common::angle_diff(chord_yaw, mid_yaw)), 1e-3) << i;
  }
  EXPECT_GT(max_k, 1.0 / 1.5);  // tighter than the semicircle, which has a curvature jump
  EXPECT_LT(max_k, 2.0);
}

TEST(TestPaths, CombPathHasARectangularTurnaround) {
  TwoRowConfig c;
  const orchard::common::Path p = make_comb_path(c);
  EXPECT_FALSE(orchard::common::validate_path(p).has_value());
  EXPECT_NEAR(p.length_m(), 2 * 20.0 + 2 * 1.5 + 3.0, 1e-9);
  const auto spans = p.segments();
  ASSERT_EQ(spans.size(), 3u);
  // The turnaround spans from the row end to the second row's start (one sample each side).
  EXPECT_NEAR(spans[1].s_begin_m, 20.0, 0.051);
  EXPECT_NEAR(spans[1].s_end_m - spans[1].s_begin_m, 6.0, 0.101);
  double max_x = 0.0;
  for (const auto& s : p.samples()) max_x = std::max(max_x, s.x_m);
  EXPECT_NEAR(max_x, 21.5, 1e-9);
}
