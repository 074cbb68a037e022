#include "tools/eval/tracking_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/angles.hpp"

using namespace orchard::eval;
using orchard::common::Path;
using orchard::common::SegmentKind;

namespace {

// Straight row along x (0..10), a semicircle of radius 1 around (10, 1), row back along y = 2.
Path u_path() {
  std::vector<orchard::common::PathSample> s;
  auto add = [&](double x, double y, double yaw, SegmentKind k) {
    orchard::common::PathSample p{x, y, yaw, 0.0, 1.0, 0.0, k};
    if (!s.empty()) p.s_m = s.back().s_m + std::hypot(x - s.back().x_m, y - s.back().y_m);
    s.push_back(p);
  };
  for (int i = 0; i <= 100; ++i) add(0.1 * i, 0.0, 0.0, SegmentKind::kRow);
  for (int i = 1; i < 60; ++i) {
    const double a = -orchard::common::kPi / 2 + orchard::common::kPi * i / 60;
    add(10.0 + std::cos(a), 1.0 + std::sin(a), a + orchard::common::kPi / 2, SegmentKind::kHeadlandTurn);
  }
  for (int i = 0; i <= 100; ++i) add(10.0 - 0.1 * i, 2.0, orchard::common::kPi, SegmentKind::kRow);
  return Path(std::move(s));
}

}  // namespace

TEST(TrackingStats, ConstantOffsetOnARow) {
  const Path p = u_path();
  std::vector<TrajectorySample> traj;
  for (int i = 0; i <= 80; ++i) traj.push_back({0.1 * i, 1.0 + 0.1 * i, -0.05, 0.02, 1.0});
  const TrackingStats st = evaluate_tracking(p, traj);
  ASSERT_TRUE(st.ok) << st.message;
  EXPECT_EQ(st.row.samples, 81u);
  EXPECT_EQ(st.turn.samples, 0u);
  EXPECT_NEAR(st.row.mean_abs_lateral_m, 0.05, 1e-12);
  EXPECT_NEAR(st.row.max_abs_lateral_m, 0.05, 1e-12);
  EXPECT_NEAR(st.row.mean_abs_heading_rad, 0.02, 1e-12);
  EXPECT_NEAR(st.row.time_s, 8.0, 1e-9);
  EXPECT_NEAR(st.points.front().lateral_m, -0.05, 1e-12);  // right of the path: negative
}

TEST(TrackingStats, SplitsRowAndTurnAndFollowsProgressAcrossTheUTurn) {
  const Path p = u_path();
  std::vector<TrajectorySample> traj;
  double t = 0.0;
  // Drive the path with +0.02 m to the left on rows, 0.1 m outside on the turn (radius 1.1).
  for (int i = 0; i <= 100; ++i) traj.push_back({t += 0.1, 0.1 * i, 0.02, 0.0, 1.0});
  for (int i = 1; i < 60; ++i) {
    const double a = -orchard::common::kPi / 2 + orchard::common::kPi * i / 60;
    traj.push_back({t += 0.1, 10.0 + 1.1 * std::cos(a), 1.0 + 1.1 * std::sin(a), a + orchard::common::kPi / 2, 1.0});
  }
  for (int i = 0; i <= 100; ++i) traj.push_back({t += 0.1, 10.0 - 0.1 * i, 1.98, orchard::common::kPi, 1.0});
  traj.push_back({t += 0.1, 0.0, 1.98, orchard::common::kPi, 0.0});  // standing: skipped
  const TrackingStats st = evaluate_tracking(p, traj);
  ASSERT_TRUE(st.ok);
  EXPECT_NEAR(st.row.mean_abs_lateral_m, 0.02, 1e-6);
  EXPECT_NEAR(st.turn.mean_abs_lateral_m, 0.1, 2e-3);  // chords lie inside the arc
  EXPECT_NEAR(st.overall.max_abs_lateral_m, st.turn.max_abs_lateral_m, 1e-12);
  EXPECT_EQ(st.overall.samples, st.row.samples + st.turn.samples);
  EXPECT_EQ(st.overall.samples, traj.size() - 1);
  EXPECT_NEAR(st.progress_m, p.length_m(), 1e-9);
  // On the second row the projection must not jump back to the first row (2 m away).
  for (const auto& e : st.points) EXPECT_LT(std::abs(e.lateral_m), 0.2);
}

// A comb over `lanes` lanes 3 m apart, `length` m long, joined by semicircles (radius 1.5 m),
// sampled every 5 cm like the planner's paths.
Path comb_path(int lanes, double length) {
  std::vector<Eigen::Vector2d> pts;
  const double r = 1.5;
  for (int k = 0; k < lanes; ++k) {
    const double x = 3.0 * k;
    const bool up = k % 2 == 0;
    for (double y = 0.0; y < length; y += 0.05) pts.emplace_back(x, up ? y : length - y);
    if (k + 1 == lanes) break;
    const double cy = up ? length : 0.0;
    for (int i = 0; i < 94; ++i) {  // pi * 1.5 m in 5 cm steps
      const double a = orchard::common::kPi * i / 94.0;
      pts.emplace_back(x + r - r * std::cos(a), up ? cy + r * std::sin(a) : cy - r * std::sin(a));
    }
  }
  return Path::from_points(pts, 1.0);
}

TEST(TrackingStats, GapsInALongTrajectoryDoNotBecomeLateralError) {
  // Ten lanes of 130 m (1.3 km): the robot 5 cm left of the path everywhere, one pose per path
  // sample. Stretches of 8-12 m of poses are missing, one of them across a U-turn, as when the
  // recorder lost SIM_TRUTH while a whole-field path was being published.
  const Path p = comb_path(10, 130.0);
  std::vector<TrajectorySample> traj;
  const auto gap = [](double s) {
    return (s > 60.0 && s < 68.0) || (s > 128.0 && s < 140.0) || (s > 700.0 && s < 710.0);
  };
  for (const auto& ps : p.samples()) {
    if (gap(ps.s_m)) continue;
    const double left = ps.yaw_rad + orchard::common::kPi / 2;
    traj.push_back({ps.s_m, ps.x_m + 0.05 * std::cos(left), ps.y_m + 0.05 * std::sin(left),
                    ps.yaw_rad, 1.0});
  }
  const TrackingStats st = evaluate_tracking(p, traj);
  ASSERT_TRUE(st.ok) << st.message;
  EXPECT_NEAR(st.progress_m, p.length_m(), 0.1);
  EXPECT_NEAR(st.overall.max_abs_lateral_m, 0.05, 0.01);  // no jump to a window end or a lane 3 m off
  EXPECT_NEAR(st.row.mean_abs_lateral_m, 0.05, 1e-3);
}

TEST(TrackingStats, EmptyInputsAreReportedNotCrashed) {
  EXPECT_FALSE(evaluate_tracking(Path{}, std::vector<TrajectorySample>{{0, 0, 0, 0, 1}}).ok);
  EXPECT_FALSE(evaluate_tracking(u_path(), std::vector<TrajectorySample>{}).ok);
}
