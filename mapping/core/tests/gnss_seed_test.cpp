// RTK seeding: the fix interpolation, the antenna lever arm and the LiDAR motion between two
// RTK poses, against closed forms; the track's acceptance and order.
#include "mapping/core/gnss_seed.hpp"
#include "mapping/core/odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace orchard::mapping {
namespace {

constexpr double kPi = std::numbers::pi;

GnssFix fix(double t, Eigen::Vector3d p, double yaw, int quality = 4, bool heading = true) {
  GnssFix f;
  f.stamp_s = t;
  f.p_enu_m = p;
  f.yaw_enu_rad = yaw;
  f.fix_quality = quality;
  f.heading_valid = heading;
  return f;
}

Eigen::Isometry3d planar(double x, double y, double z, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

TEST(GnssSeed, InterpolatesPositionAndHeadingAlongTheShorterArc) {
  // Heading 170 deg then -170 deg: the shorter arc passes through 180 deg, not through 0.
  const std::vector<GnssFix> fixes = {fix(1.0, {0, 0, 0}, 170.0 * kPi / 180),
                                      fix(1.2, {2, 4, 1}, -170.0 * kPi / 180)};
  const std::optional<GnssFix> mid = interpolate_fix(fixes, 1.15, 0.15);
  ASSERT_TRUE(mid);
  EXPECT_NEAR((mid->p_enu_m - Eigen::Vector3d(1.5, 3.0, 0.75)).norm(), 0.0, 1e-12);
  // s = 0.75 of the 20 deg arc from 170 deg: 185 deg = -175 deg.
  EXPECT_NEAR(mid->yaw_enu_rad, -175.0 * kPi / 180, 1e-12);
  EXPECT_TRUE(mid->heading_valid);
  EXPECT_DOUBLE_EQ(mid->stamp_s, 1.15);
  // A fix farther than the offset: the nearer one alone; none within: nothing.
  const std::optional<GnssFix> near = interpolate_fix(fixes, 0.95, 0.15);
  ASSERT_TRUE(near);
  EXPECT_DOUBLE_EQ(near->stamp_s, 1.0);
  EXPECT_FALSE(interpolate_fix(fixes, 0.8, 0.15));
  EXPECT_FALSE(interpolate_fix(fixes, 1.4, 0.15));
  EXPECT_FALSE(interpolate_fix(std::vector<GnssFix>{}, 1.0, 0.15));
  // One side without heading: the interpolated fix has none.
  const std::vector<GnssFix> half = {fix(1.0, {0, 0, 0}, 0.0), fix(1.1, {1, 0, 0}, 0.0, 4, false)};
  EXPECT_FALSE(interpolate_fix(half, 1.05, 0.15)->heading_valid);
}

// Property: from a random true base pose, the antenna it carries and the heading its baseline
// shows, base_pose_from_fix recovers the pose (antenna = p + R(yaw) a, antenna yaw = yaw + offset).
TEST(GnssSeed, LeverArmAndHeadingOffsetRecoverTheBasePose) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const GnssMount mount{Eigen::Vector3d(u(rng), u(rng), 1 + u(rng)), 0.3 * u(rng)};
    const Eigen::Isometry3d T_true = planar(50 * u(rng), 50 * u(rng), u(rng), kPi * u(rng));
    const Eigen::Vector3d antenna = T_true * mount.antenna_base_m;
    const double yaw_antenna = std::atan2(T_true.linear()(1, 0), T_true.linear()(0, 0)) +
                               mount.heading_offset_rad;
    const Eigen::Isometry3d T = base_pose_from_fix(antenna, yaw_antenna, mount);
    EXPECT_LT((T.translation() - T_true.translation()).norm(), 1e-9);
    EXPECT_LT((T.linear() - T_true.linear()).norm(), 1e-9);
  }
  // The lever arm matters: a turn on the spot moves the rear antenna on a circle, not the base.
  const GnssMount rear{Eigen::Vector3d(-0.5, 0, 0.8), 0.0};
  const Eigen::Isometry3d a = base_pose_from_fix(Eigen::Vector3d(-0.5, 0, 0.8), 0.0, rear);
  const Eigen::Isometry3d b = base_pose_from_fix(Eigen::Vector3d(0, -0.5, 0.8), kPi / 2, rear);
  EXPECT_LT((a.translation() - b.translation()).norm(), 1e-12);
}

// The LiDAR's motion between two base poses takes the first LiDAR pose onto the second.
TEST(GnssSeed, LidarMotionComposesWithTheMount) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d T_base_lidar = planar(0.2, -0.1, 1.0, 0.05);
  T_base_lidar.rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  for (int i = 0; i < 100; ++i) {
    const Eigen::Isometry3d a = planar(10 * u(rng), 10 * u(rng), u(rng), kPi * u(rng));
    const Eigen::Isometry3d b = planar(10 * u(rng), 10 * u(rng), u(rng), kPi * u(rng));
    const Eigen::Isometry3d m = lidar_motion(a, b, T_base_lidar);
    EXPECT_LT(((a * T_base_lidar * m).matrix() - (b * T_base_lidar).matrix()).norm(), 1e-9);
  }
  // Straight ahead 1.5 m: a LiDAR on the axis moves 1.5 m along its x, whatever the yaw.
  const Eigen::Isometry3d m =
      lidar_motion(planar(3, 4, 0, 0.7), planar(3 + 1.5 * std::cos(0.7), 4 + 1.5 * std::sin(0.7), 0,
                                               0.7), planar(0, 0, 1, 0));
  EXPECT_LT((m.translation() - Eigen::Vector3d(1.5, 0, 0)).norm(), 1e-12);
}

// A circle at constant speed sampled by 10 Hz fixes: between two fixes the interpolated base pose
// is off the circle by at most the chord's sagitta r (1 - cos(dtheta / 2)), and its heading is
// exact (the yaw rate is constant).
TEST(GnssSeed, TrackOnACircleWithinTheChordSagitta) {
  const double r = 5.0, omega = 0.3;  // 1.5 m/s on a 5 m circle
  const GnssMount mount{Eigen::Vector3d(-0.5, 0.1, 0.8), 0.02};
  auto truth = [&](double t) {
    const double th = omega * t;
    return planar(r * std::sin(th), r * (1 - std::cos(th)), 0.0, th);
  };
  GnssSeedConfig cfg;
  GnssTrack track(cfg, mount);
  // Added out of order (every other one late), plus ones the track must refuse.
  for (int k = 0; k <= 100; k += 2) {
    const double t = 0.1 * k;
    const Eigen::Isometry3d T = truth(t);
    EXPECT_TRUE(track.add(fix(t, T * mount.antenna_base_m, omega * t + mount.heading_offset_rad)));
  }
  for (int k = 1; k <= 100; k += 2) {
    const double t = 0.1 * k;
    const Eigen::Isometry3d T = truth(t);
    EXPECT_TRUE(track.add(fix(t, T * mount.antenna_base_m, omega * t + mount.heading_offset_rad)));
  }
  EXPECT_FALSE(track.add(fix(3.33, {100, 100, 0}, 0.0, 5)));        // RTK float
  EXPECT_FALSE(track.add(fix(3.36, {100, 100, 0}, 0.0, 4, false)));  // no heading
  EXPECT_EQ(track.size(), 101u);
  const double lever = mount.antenna_base_m.head<2>().norm();
  for (double t = 0.0; t <= 10.0; t += 0.037) {
    const std::optional<Eigen::Isometry3d> T = track.base_pose(t);
    ASSERT_TRUE(T) << t;
    const Eigen::Isometry3d T_true = truth(t);
    // The antenna runs on a circle of radius |centre - antenna|, up to r + lever.
    EXPECT_LE((T->translation() - T_true.translation()).norm(),
              (r + lever) * (1 - std::cos(omega * 0.1 / 2)) + 1e-9)
        << t;
    EXPECT_LT(Eigen::AngleAxisd(T->linear().transpose() * T_true.linear()).angle(), 1e-9) << t;
  }
  EXPECT_FALSE(track.base_pose(10.3));  // beyond the last fix by more than the offset
  track.forget_before(5.0);
  EXPECT_FALSE(track.base_pose(4.0));
  EXPECT_TRUE(track.base_pose(6.0));
  // Disabled: nothing is accepted.
  cfg.enabled = false;
  GnssTrack off(cfg, mount);
  EXPECT_FALSE(off.add(fix(1.0, {0, 0, 0}, 0.0)));
  cfg.max_time_offset_s = -1;
  EXPECT_THROW(GnssTrack(cfg, mount), std::invalid_argument);
}

TEST(GnssSeed, QualityOrderPutsRtkFloatBelowFixed) {
  EXPECT_TRUE(gga_quality_at_least(4, 4));
  EXPECT_FALSE(gga_quality_at_least(5, 4));  // float is not fixed, though 5 > 4
  EXPECT_TRUE(gga_quality_at_least(4, 5));
  EXPECT_TRUE(gga_quality_at_least(5, 5));
  EXPECT_FALSE(gga_quality_at_least(2, 5));
  EXPECT_TRUE(gga_quality_at_least(2, 1));
  for (int q : {0, 6, 7, 8, 9}) EXPECT_FALSE(gga_quality_at_least(q, 0)) << q;
}

TEST(GnssSeed, ScaledMotionIsTheConstantVelocityFraction) {
  const Eigen::Isometry3d T = planar(1.5, 0.3, 0.0, 0.2);
  const Eigen::Isometry3d tenth = scale_motion(T, 0.1);
  EXPECT_LT((tenth.translation() - 0.1 * T.translation()).norm(), 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(tenth.linear()).angle(), 0.02, 1e-12);
  EXPECT_TRUE(scale_motion(T, 1.0).isApprox(T, 1e-12));
}

}  // namespace
}  // namespace orchard::mapping
