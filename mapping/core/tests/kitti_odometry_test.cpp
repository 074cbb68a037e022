#include "mapping/core/slam_pipeline.hpp"
#include "mapping/core/testing/real_data.hpp"

#include <gtest/gtest.h>

namespace orchard::mapping {
namespace {

std::vector<Scan> kitti_frames() {
  std::vector<Scan> scans;
  for (int i = 0; i <= 5; ++i) {
    if (!testdata::exists(testdata::kitti_frame(i))) return {};
    scans.push_back(testdata::read_kitti_bin(testdata::kitti_frame(i), 0.1 * i));
  }
  return scans;
}

// Over frames 0-5 the car drives straight ahead at ~7 m/s: independent LiDAR registrations
// give 0.69-0.74 m per frame (the official ground truth says 0.86 m; see the data README).
void expect_kitti_motion(const std::vector<Eigen::Isometry3d>& poses) {
  ASSERT_EQ(poses.size(), 6u);
  for (size_t i = 1; i < poses.size(); ++i) {
    const Eigen::Isometry3d d = poses[i - 1].inverse() * poses[i];
    const double step = d.translation().norm();
    EXPECT_GT(step, 0.66) << "frame " << i;
    EXPECT_LT(step, 0.77) << "frame " << i;
    EXPECT_GT(d.translation().x(), 0.97 * step) << "frame " << i << " not forward";
    EXPECT_LT(Eigen::AngleAxisd(d.linear()).angle() * 180 / M_PI, 1.0) << "frame " << i;
  }
}

SlamConfig kitti_config() {
  SlamConfig cfg;
  cfg.sensor = SensorModel::kitti_hdl64e();
  cfg.T_base_lidar.translation() = Eigen::Vector3d(0, 0, 1.73);
  cfg.enable_loop_closure = false;
  return cfg;
}

TEST(KittiOdometry, ScanToScanFeaturesOnly) {
  const auto scans = kitti_frames();
  if (scans.empty()) GTEST_SKIP() << "KITTI frames absent under " << testdata::data_dir();
  SlamConfig cfg = kitti_config();
  cfg.mapping.enable_scan_to_map = false;
  const common::SimClock clock;  // timings are not under test
  SlamPipeline slam(cfg, clock);
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& s : scans) {
    const FrameReport r = slam.process(s);
    ASSERT_TRUE(r.ok) << r.skip_reason;
    EXPECT_GT(r.edge_features, 100);
    EXPECT_GT(r.planar_features, 100);
    poses.push_back(r.T_map_lidar);
  }
  expect_kitti_motion(poses);
}

TEST(KittiOdometry, FullPipelineWithNdtIcp) {
  const auto scans = kitti_frames();
  if (scans.empty()) GTEST_SKIP() << "KITTI frames absent under " << testdata::data_dir();
  const common::SimClock clock;  // timings are not under test
  const SlamConfig cfg = kitti_config();
  SlamPipeline slam(cfg, clock);
  std::vector<Eigen::Isometry3d> poses;
  int matched = 0;
  for (const auto& s : scans) {
    const FrameReport r = slam.process(s);
    ASSERT_TRUE(r.ok) << r.skip_reason;
    matched += r.scan_to_map_used;
    poses.push_back(r.T_map_lidar);
  }
  // The first keyframe's local map is applied cfg.backend.apply_after_frames frames after the
  // first sweep (the back end's hand-off); every sweep from then on is matched scan-to-map.
  EXPECT_EQ(matched, static_cast<int>(scans.size()) - cfg.backend.apply_after_frames);
  expect_kitti_motion(poses);
  const SlamResult res = slam.finish();
  EXPECT_EQ(res.trajectory.size(), 6u);
  EXPECT_GE(res.keyframes.size(), 3u);
  EXPECT_GT(res.map_points.size(), 10000u);
  // The map frame is the base frame of the first scan: the ground lies near z = 0.
  EXPECT_NEAR(res.trajectory.front().T_map_lidar.translation().z(), 1.73, 1e-9);
}

}  // namespace
}  // namespace orchard::mapping
