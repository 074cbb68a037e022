#include "tools/vineyard/drive.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/angles.hpp"
#include "tools/vineyard/gnss.hpp"
#include "tools/vineyard/tests/test_util.hpp"

namespace orchard::vineyard {
namespace {

TEST(Drive, InspectionLoopGoesUpOneLaneAndBackTwoRowsOver) {
  const World w = build_world(testing::small_world_config());
  DriveConfig c;
  const common::Path route = make_route(w, c);
  const double x0 = w.lane_x_m(c.first_lane), x1 = w.lane_x_m(c.first_lane + c.lanes_apart);
  const double rows = w.row_y1_m() - w.row_y0_m();
  const double radius = 0.5 * (x1 - x0);
  EXPECT_NEAR(route.length_m(), c.approach_m + 2 * rows + 2 * M_PI * radius + c.loop_overlap_m,
              0.01);
  double min_x = 1e9, max_x = -1e9;
  for (const auto& s : route.samples()) {
    min_x = std::min(min_x, s.x_m);
    max_x = std::max(max_x, s.x_m);
    if (s.kind == common::SegmentKind::kHeadlandTurn) {
      EXPECT_NEAR(std::abs(s.curvature_radpm), 1.0 / radius, 1e-9);
    }
  }
  EXPECT_NEAR(min_x, x0, 1e-9);
  EXPECT_NEAR(max_x, x1, 1e-9);
  // The loop closes: it ends on the start lane, north of where the rows begin, heading north.
  const auto& last = route.samples().back();
  EXPECT_NEAR(last.x_m, x0, 1e-6);
  EXPECT_NEAR(last.y_m, w.row_y0_m() + c.loop_overlap_m, 1e-6);
  EXPECT_NEAR(common::wrap_angle(last.yaw_rad - M_PI / 2), 0.0, 1e-6);
}

TEST(Drive, TrajectoryMovesAtTheConfiguredSpeedOnTheGround) {
  const World w = build_world(testing::small_world_config());
  DriveConfig c;
  c.vehicle = "kinematic";
  const common::Path route = make_route(w, c);
  const Trajectory traj = drive_route(w, route, c);
  EXPECT_NEAR(traj.duration_s(), route.length_m() / c.speed_mps + c.speed_mps / c.accel_mps2,
              0.02);
  EXPECT_NEAR(traj.length_m(), route.length_m(), 1e-3);
  for (double t = 0.05; t < traj.duration_s() - 0.1; t += 0.37) {
    const Eigen::Vector3d a = traj.at(t).p_map_m, b = traj.at(t + 0.02).p_map_m;
    const double speed = (b - a).head<2>().norm() / 0.02;
    EXPECT_LE(speed, c.speed_mps + 1e-3);
    if (t > 2.5 && t < traj.duration_s() - 2.5) {
      EXPECT_NEAR(speed, c.speed_mps, 1e-3);
    }
    const TrajectorySample s = traj.at(t);
    EXPECT_NEAR(s.p_map_m.z(), w.ground.height(s.p_map_m.x(), s.p_map_m.y()), 1e-3);
    EXPECT_LT(std::abs(s.roll_rad), 0.1);
    EXPECT_LT(std::abs(s.pitch_rad), 0.1);
  }
}

TEST(Drive, ThePlantFollowsTheRouteCloselyAndStopsAtItsEnd) {
  const World w = build_world(testing::small_world_config());
  DriveConfig c;
  ASSERT_EQ(c.vehicle, "plant");
  const common::Path route = make_route(w, c);
  const Trajectory traj = drive_route(w, route, c);
  EXPECT_NEAR(traj.length_m(), route.length_m(), 0.06);
  EXPECT_LT(traj.duration_s(), route.length_m() / c.speed_mps + 10.0);
  double max_row = 0.0, max_turn = 0.0;
  for (const TrajectorySample& s : traj.samples()) {
    const auto proj = route.project_near(s.p_map_m.head<2>(), s.s_m, 1.0, 1.0);
    double& m = proj.kind == common::SegmentKind::kHeadlandTurn ? max_turn : max_row;
    m = std::max(m, std::abs(proj.lateral_error_m));
    EXPECT_LE(s.v_mps, c.speed_mps * 1.05);
  }
  EXPECT_LT(max_row, 0.15);   // slip and roughness move it, the driver brings it back
  EXPECT_LT(max_turn, 0.4);
  EXPECT_GT(max_row, 1e-4);   // and it is not the kinematic stand-in
  const TrajectorySample mid = traj.at(0.5 * traj.duration_s());
  EXPECT_NEAR(mid.v_mps, c.speed_mps, 0.1);
}

TEST(Drive, CoverageVisitsEveryLane) {
  const World w = build_world(testing::small_world_config());
  DriveConfig c;
  c.route = RouteKind::kCoverage;
  c.first_lane = -1;
  const common::Path route = make_route(w, c);
  const int lanes = static_cast<int>(w.rows.size()) + 1;
  std::vector<int> seen(static_cast<std::size_t>(lanes), 0);
  for (const auto& s : route.samples()) {
    if (s.kind != common::SegmentKind::kRow) continue;
    const int k = static_cast<int>(std::lround(s.x_m / w.config.field.row_spacing_m)) - 1;
    ASSERT_GE(k, -1);
    ++seen[static_cast<std::size_t>(k + 1)];
  }
  for (int k = 0; k < lanes; ++k) EXPECT_GT(seen[static_cast<std::size_t>(k)], 100) << k;
}

TEST(Gnss, FixesFollowTheTrajectoryWithCentimetreNoise) {
  const World w = build_world(testing::small_world_config());
  DriveConfig dc;
  const Trajectory traj = drive_route(w, make_route(w, dc), dc);
  GnssConfig gc;
  gc.correlation_time_s = 0.5;  // short, so that one drive gives many independent errors
  const common::LocalEnu enu(w.config.datum);
  const std::vector<GnssFix> fixes = simulate_gnss(traj, enu, gc);
  ASSERT_EQ(static_cast<int>(fixes.size()), static_cast<int>(traj.duration_s() * 10) + 1);
  double s2 = 0, heading_err2 = 0;
  for (const GnssFix& f : fixes) {
    const Eigen::Vector3d e = f.p_map_m - f.p_true_map_m;
    s2 += e.x() * e.x() + e.y() * e.y();
    const Eigen::Vector3d back = enu.to_enu(f.geodetic);
    EXPECT_NEAR((back - f.p_map_m).norm(), 0.0, 1e-6);
    const double yaw = traj.at(f.t_s).yaw_rad;
    heading_err2 += std::pow(common::wrap_angle(f.yaw_enu_rad - yaw), 2);
    EXPECT_NEAR(common::wrap_angle(common::heading_deg_to_enu_yaw(f.heading_true_deg) -
                                   f.yaw_enu_rad), 0.0, 1e-9);
    // The primary antenna rides rigidly on the (tilting) base at its lever arm.
    const Eigen::Vector3d base = traj.at(f.t_s).p_map_m;
    EXPECT_NEAR((f.p_true_map_m - base).norm(), gc.primary_antenna_m.norm(), 1e-9);
    EXPECT_NEAR((f.p_true_map_m - base).head<2>().norm(), 0.5, 0.06);
  }
  const double sigma = std::sqrt(s2 / (2.0 * fixes.size()));
  EXPECT_NEAR(sigma, gc.sigma_horizontal_m, 0.3 * gc.sigma_horizontal_m);
  EXPECT_NEAR(std::sqrt(heading_err2 / fixes.size()) * 180 / M_PI, gc.heading_sigma_deg, 0.05);
}

}  // namespace
}  // namespace orchard::vineyard

namespace orchard::vineyard {
namespace {

TEST(Drive, CoverageEveryOtherLaneDrivesOddLanesAndTheLastOneInAboutHalfTheLength) {
  const World w = build_world(testing::small_world_config());
  DriveConfig c;
  c.route = RouteKind::kCoverage;
  c.first_lane = -1;
  const double all_m = make_route(w, c).length_m();
  c.coverage_lane_step = 2;
  const common::Path route = make_route(w, c);
  const int lanes = static_cast<int>(w.rows.size()) + 1;  // lanes -1 .. rows - 1
  std::vector<int> seen(static_cast<std::size_t>(lanes), 0);
  for (const auto& s : route.samples()) {
    if (s.kind != common::SegmentKind::kRow) continue;
    const int k = static_cast<int>(std::lround(s.x_m / w.config.field.row_spacing_m)) - 1;
    ++seen[static_cast<std::size_t>(k + 1)];
  }
  for (int k = -1; k < lanes - 1; ++k) {
    const bool driven = (k + 1) % 2 == 0 || k == lanes - 2;
    EXPECT_EQ(seen[static_cast<std::size_t>(k + 1)] > 100, driven) << "lane " << k;
  }
  // Rows dominate the length: about half the lanes, so a bit over half the route.
  const int driven = (lanes + 1) / 2 + ((lanes - 1) % 2 == 1 ? 1 : 0);
  EXPECT_LT(route.length_m(), all_m * (driven + 1.0) / lanes);
  EXPECT_GT(route.length_m(), all_m * (driven - 1.0) / lanes);
  // The path stays smooth: U-turns of radius one lane spacing, no jumps between samples.
  for (std::size_t i = 1; i < route.size(); ++i) {
    EXPECT_LT(std::hypot(route[i].x_m - route[i - 1].x_m, route[i].y_m - route[i - 1].y_m), 0.06);
  }
}

}  // namespace
}  // namespace orchard::vineyard
