#include "mapping/core/slam_pipeline.hpp"
#include "mapping/core/testing/slam_config.hpp"
#include "mapping/core/testing/synthetic_scene.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <random>

namespace orchard::mapping {
namespace {

TEST(SlamPipeline, BadInputIsSkippedAndCounted) {
  const common::SimClock clock;  // timings are not under test
  SlamPipeline slam(testing::synthetic_slam_config(), clock);
  Scan empty;
  EXPECT_EQ(slam.process(empty).skip_reason, "empty_scan");
  Scan nan_scan;
  nan_scan.points_lidar.assign(500, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  const FrameReport r = slam.process(nan_scan);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.skip_reason, "too_few_points");
  EXPECT_EQ(r.invalid_points, 500);
  Scan bad_ring;
  bad_ring.points_lidar.assign(3, Eigen::Vector3f(5, 0, 0));
  bad_ring.ring = {0, 1, 99};
  EXPECT_EQ(slam.process(bad_ring).skip_reason, "bad_ring_index");
  Scan bad_time = bad_ring;
  bad_time.ring.clear();
  bad_time.time_s = {0.f};
  EXPECT_EQ(slam.process(bad_time).skip_reason, "bad_time_field");
  const SlamResult res = slam.finish();
  EXPECT_EQ(res.stats.frames, 4);
  EXPECT_EQ(res.stats.frames_skipped, 4);
  EXPECT_EQ(res.stats.skipped.at("empty_scan"), 1);
  EXPECT_TRUE(res.keyframes.empty());
  EXPECT_TRUE(res.map_points.empty());
}

TEST(SlamPipeline, InvalidConfigRejectedAtConstruction) {
  const common::SimClock clock;
  SlamConfig cfg = testing::synthetic_slam_config();
  cfg.sensor.beam_altitudes_rad = {0.1};
  EXPECT_THROW(SlamPipeline(cfg, clock), std::invalid_argument);
  cfg = testing::synthetic_slam_config();
  cfg.mapping.keyframe_distance_m = 0.0;
  EXPECT_THROW(SlamPipeline(cfg, clock), std::invalid_argument);
  cfg = testing::synthetic_slam_config();
  cfg.odometry.knn = 40;
  EXPECT_THROW(SlamPipeline(cfg, clock), std::invalid_argument);
}

/// Advances by 1 ms on every read: the stage times must be counted in this clock's ticks.
class TickingClock final : public common::Clock {
 public:
  int64_t now_ns() const override { return ticks_.fetch_add(1) * 1'000'000; }

 private:
  mutable std::atomic<int64_t> ticks_{0};  // the back-end thread reads it too
};

TEST(SlamPipeline, StageTimesComeFromTheInjectedClock) {
  const auto scene = testing::vineyard_scene(4, 40.0);
  const SlamConfig cfg = testing::synthetic_slam_config();
  const common::SimClock frozen;
  const TickingClock ticking;
  SlamPipeline still(cfg, frozen), moving(cfg, ticking);
  for (int k = 0; k < 3; ++k) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(0.3 * k, 1.5, 1.0);
    const Scan scan = testing::simulate_scan(scene, cfg.sensor, T, 0.1 * k);
    const FrameReport a = still.process(scan);
    const FrameReport b = moving.process(scan);
    ASSERT_TRUE(a.ok && b.ok);
    EXPECT_EQ(a.total_ms, 0.0);  // a frozen clock: no time passes, whatever the machine
    EXPECT_GE(b.total_ms, 1.0);  // at least one tick between the first and the last read
    EXPECT_NEAR(b.total_ms, std::round(b.total_ms), 1e-6);  // whole ticks only
  }
}

TEST(SlamPipeline, PosesStayRotationsOverALongStraightDrive) {
  // A pose fed back every scan (velocity = T_last^-1 T_curr with Isometry's transpose inverse)
  // amplifies rounding off SO(3) geometrically; 60 scans are enough to see it explode.
  const auto scene = testing::vineyard_scene(4, 40.0);
  const SlamConfig cfg = testing::synthetic_slam_config();
  const common::SimClock clock;
  SlamPipeline slam(cfg, clock);
  for (int k = 0; k < 60; ++k) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(5.0 + 0.1 * k, 4.5, 1.0);
    const FrameReport r = slam.process(testing::simulate_scan(scene, cfg.sensor, T, 0.1 * k));
    ASSERT_TRUE(r.ok) << r.skip_reason;
    const Eigen::Matrix3d R = r.T_map_lidar.linear();
    ASSERT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-9) << "scan " << k;
    // Across the rows and in height the scene pins the pose; along idealised continuous rows
    // the slide is a known weakness (README): bounded there, not exploding.
    const Eigen::Vector3d p = r.T_map_lidar.translation();
    ASSERT_LT(std::abs(p.y()), 0.3) << "scan " << k;
    ASSERT_LT(std::abs(p.z() - 1.0), 0.3) << "scan " << k;
    ASSERT_LT(std::abs(p.x() - 0.1 * k), 5.0) << "scan " << k;
  }
}

TEST(SlamPipeline, SyntheticLaneRtkFactorsRemoveAlongRowDrift) {
  // 3 s along a lane between two idealised vine rows (continuous canopy boxes: the along-row
  // direction is nearly unobservable for LiDAR) at 1 m/s, distorted, 1 cm noise. RTK fixes of
  // an antenna 0.5 m behind / 1.3 m above the base (2 cm noise) must georeference the
  // trajectory in ENU to within 5 cm.
  const auto scene = testing::vineyard_scene(4, 40.0);
  SlamConfig cfg = testing::synthetic_slam_config();
  cfg.antenna_base_m = Eigen::Vector3d(-0.5, 0.0, 1.3);
  const common::SimClock clock;  // timings are not under test
  SlamPipeline slam(cfg, clock);
  std::mt19937 rng(4);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<Eigen::Isometry3d> truth_base;
  for (int k = 0; k < 30; ++k) {
    Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();
    T_world_lidar.translation() = Eigen::Vector3d(5.0 + 0.1 * k, 4.5, 1.0);
    const Eigen::Isometry3d T_world_base = T_world_lidar * cfg.T_base_lidar.inverse();
    truth_base.push_back(T_world_base);
    const FrameReport r = slam.process(testing::simulate_scan(
        scene, cfg.sensor, T_world_lidar, 0.1 * k, 0.01, 50 + static_cast<unsigned>(k),
        Eigen::Vector3d(1.0, 0, 0)));
    ASSERT_TRUE(r.ok) << r.skip_reason;
    GnssFix fix;
    fix.stamp_s = 0.1 * k;
    fix.p_enu_m = T_world_base * cfg.antenna_base_m + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    fix.std_enu_m = Eigen::Vector3d(0.02, 0.02, 0.02);
    slam.add_gnss(fix);
  }
  const SlamResult res = slam.finish();
  ASSERT_TRUE(res.georeferenced);
  ASSERT_EQ(res.trajectory.size(), 30u);
  EXPECT_GT(res.stats.gnss_factors, 2);
  // The RTK factors sit on the keyframes: those must be within 5 cm in ENU. (Frames between
  // keyframes keep their LiDAR-relative pose, which here slides along the row.)
  double sq = 0.0;
  for (const auto& kf : res.keyframes) {
    const auto k = static_cast<size_t>(std::lround(kf.stamp_s / 0.1));
    const Eigen::Isometry3d T_base = kf.T_map_lidar * cfg.T_base_lidar.inverse();
    sq += (T_base.translation() - truth_base[k].translation()).squaredNorm();
  }
  EXPECT_LT(std::sqrt(sq / static_cast<double>(res.keyframes.size())), 0.05);
  for (const auto& kf : res.keyframes) EXPECT_FALSE(kf.points_lidar.empty());
}

}  // namespace
}  // namespace orchard::mapping
