// Tilt from the ground around a keyframe (ground_tilt.hpp) on a rough, sloped synthetic
// terrain: the keyframe's scan is the terrain seen from its true pose; its estimate carries a
// known tilt error, which the estimate must undo. The terrain's slope and roughness are not
// known to the estimator: only the ground points under the other keyframes.
#include "mapping/core/ground_tilt.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace orchard::mapping {
namespace {

/// The paper plot's grade (0.4 % east, -0.2 % north) with 4 cm of roughness [m].
double terrain_z(double x, double y) {
  return 0.004 * x - 0.002 * y + 0.04 * std::sin(2 * M_PI * x / 7.0) * std::cos(2 * M_PI * y / 9.0);
}

Eigen::Vector3d terrain_normal(double x, double y) {
  const double h = 1e-4;
  const double gx = (terrain_z(x + h, y) - terrain_z(x - h, y)) / (2 * h);
  const double gy = (terrain_z(x, y + h) - terrain_z(x, y - h)) / (2 * h);
  return Eigen::Vector3d(-gx, -gy, 1.0).normalized();
}

/// The base standing on the terrain at (x, y), heading `yaw`: its z axis the terrain normal.
Eigen::Isometry3d base_on_terrain(double x, double y, double yaw) {
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d tilt =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), terrain_normal(x, y)).toRotationMatrix();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = tilt * R_yaw;
  T.translation() = Eigen::Vector3d(x, y, terrain_z(x, y));
  return T;
}

Eigen::Isometry3d lidar_on_base() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().z() = 1.0;
  return T;
}

/// The terrain (every 0.1 m within 16 m) and a few posts, seen from T_map_base, LiDAR frame.
PointCloud scan_from(const Eigen::Isometry3d& T_map_base) {
  const Eigen::Isometry3d T_lidar_map = (T_map_base * lidar_on_base()).inverse();
  const Eigen::Vector3d o = T_map_base.translation();
  PointCloud out;
  for (double dx = -16; dx <= 16; dx += 0.1)
    for (double dy = -16; dy <= 16; dy += 0.1) {
      const double x = o.x() + dx, y = o.y() + dy;
      out.push_back((T_lidar_map * Eigen::Vector3d(x, y, terrain_z(x, y))).cast<float>());
    }
  for (double px = o.x() - 12; px <= o.x() + 12; px += 5.5)  // posts along a row
    for (double z = 0.0; z < 2.0; z += 0.05)
      out.push_back((T_lidar_map * Eigen::Vector3d(px, o.y() + 1.5, terrain_z(px, o.y() + 1.5) + z)).cast<float>());
  return out;
}

/// Keyframes every 3 m along lanes 3 m apart (x = 0, 3, ..., 18): their base origins.
std::vector<Eigen::Vector3d> lane_ground(int lanes) {
  std::vector<Eigen::Vector3d> g;
  for (int l = 0; l < lanes; ++l)
    for (double y = 0; y <= 60; y += 3.0) g.push_back(base_on_terrain(3.0 * l, y, M_PI / 2).translation());
  return g;
}

Eigen::Isometry3d with_tilt_error(const Eigen::Isometry3d& T, double roll, double pitch) {
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  e.linear() = (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY())).toRotationMatrix();
  return T * e;
}

TEST(GroundTilt, UndoesATiltErrorOnRoughSlopedGround) {
  const GroundTiltConfig cfg;
  const Eigen::Isometry3d T_true = base_on_terrain(9.0, 30.0, M_PI / 2);
  const GroundSamples own = sample_ground(scan_from(T_true), lidar_on_base(), cfg);
  const std::vector<Eigen::Vector3d> ground = lane_ground(7);
  for (const auto& [roll, pitch] : {std::pair{0.0, 0.0}, {0.024, 0.0}, {-0.01, 0.015}, {0.05, -0.03}}) {
    const TiltEstimate t = estimate_tilt(own, with_tilt_error(T_true, roll, pitch), ground, cfg);
    ASSERT_TRUE(t.ok) << t.why;
    // The corrected pose T_est * Rot(delta) is the true one: delta undoes the error.
    const Eigen::Isometry3d T_fixed =
        with_tilt_error(T_true, roll, pitch) *
        Eigen::Isometry3d(Eigen::AngleAxisd(t.delta_rad.norm() > 0 ? t.delta_rad.norm() : 0.0,
                                            t.delta_rad.norm() > 0
                                                ? Eigen::Vector3d(t.delta_rad.x(), t.delta_rad.y(), 0).normalized()
                                                : Eigen::Vector3d::UnitX()));
    const Eigen::Vector3d z_fixed = T_fixed.linear().col(2), z_true = T_true.linear().col(2);
    EXPECT_LT(std::acos(std::min(1.0, z_fixed.dot(z_true))), 0.0015)  // 0.09 deg
        << "error roll " << roll << " pitch " << pitch << ": delta " << t.delta_rad.transpose();
    EXPECT_GE(t.samples, 40);
    EXPECT_LT(t.rms_m, 0.03);
  }
}

TEST(GroundTilt, OneLaneAloneIsRefused) {
  const GroundTiltConfig cfg;
  const Eigen::Isometry3d T_true = base_on_terrain(9.0, 30.0, M_PI / 2);
  const GroundSamples own = sample_ground(scan_from(T_true), lidar_on_base(), cfg);
  // Only the keyframe's own lane (x = 9): ahead and behind, nothing across, so roll is open.
  std::vector<Eigen::Vector3d> one_lane;
  for (double y = 0; y <= 60; y += 1.0) one_lane.push_back(base_on_terrain(9.0, y, M_PI / 2).translation());
  const TiltEstimate t = estimate_tilt(own, T_true, one_lane, cfg);
  EXPECT_FALSE(t.ok);
  EXPECT_EQ(t.why, "ground points along one line only");
  // And far from every keyframe: nothing to level on.
  const TiltEstimate far = estimate_tilt(own, base_on_terrain(200.0, 30.0, 0.0), lane_ground(7), cfg);
  EXPECT_FALSE(far.ok);
  EXPECT_EQ(far.why, "too few ground points");
}

TEST(GroundTilt, SamplesKeepTheLowPercentileOfACell) {
  GroundTiltConfig cfg;
  cfg.min_range_m = 0.0;
  PointCloud pts;
  for (int i = 0; i < 10; ++i) pts.emplace_back(3.2f, 4.1f, static_cast<float>(-1.0 + 0.1 * i));  // LiDAR at 1 m
  const GroundSamples g = sample_ground(pts, lidar_on_base(), cfg);
  double z = 0.0;
  ASSERT_TRUE(g.at(3.1, 4.3, &z));  // same 0.5 m cell
  EXPECT_NEAR(z, 0.1, 1e-6);        // the 20th percentile of 0.0 .. 0.9 in the base frame
  EXPECT_FALSE(g.at(3.6, 4.3, &z));
}

TEST(GroundTilt, ConfigIsValidated) {
  GroundTiltConfig c;
  c.validate();
  c.cell_m = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.max_range_m = c.min_range_m;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.sigma_rad = std::nan("");
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = {};
  c.cell_percentile = 1.5;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace orchard::mapping
