#include "mapping/core/segmentation.hpp"
#include "mapping/core/testing/synthetic_scene.hpp"

#include <gtest/gtest.h>

namespace orchard::mapping {
namespace {

using testing::Box;
using testing::Cylinder;
using testing::Scene;

constexpr double kDeg = M_PI / 180.0;

Eigen::Isometry3d sensor_at(double height) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, height);
  return T;
}

TEST(RangeImage, RowsFromRingsOrAltitude) {
  Scene scene;
  scene.boxes.push_back({Eigen::Vector3d(5, -20, -1), Eigen::Vector3d(6, 20, 5)});
  const SensorModel sensor = SensorModel::uniform(16, 15 * kDeg, -15 * kDeg, 360);
  Scan scan = testing::simulate_scan(scene, sensor, sensor_at(1.0), 0.0);
  const RangeImage with_rings = project_to_range_image(scan, sensor);
  scan.ring.clear();
  const RangeImage from_angles = project_to_range_image(scan, sensor);
  ASSERT_EQ(with_rings.valid_pixels, static_cast<int>(scan.points_lidar.size()));
  EXPECT_EQ(with_rings.range_m, from_angles.range_m);
  // Row 0 is the lowest beam: ring 15 (-15 deg) of a top-first model.
  EXPECT_NEAR(with_rings.row_altitude_rad.front(), -15 * kDeg, 1e-12);
  // NaN and too-near points are dropped and counted.
  scan.points_lidar.push_back(Eigen::Vector3f(NAN, 0, 0));
  scan.points_lidar.push_back(Eigen::Vector3f(0.1f, 0, 0));
  EXPECT_EQ(project_to_range_image(scan, sensor).invalid_points, 2);
}

TEST(Segmentation, GroundAndObstaclesOnSyntheticScene) {
  // Sensor 1 m above flat ground; a wall, a post and a box standing on it.
  Scene scene;
  scene.cylinders.push_back({4.0, 2.0, 0.08, 0.0, 2.0});
  scene.boxes.push_back({Eigen::Vector3d(8, -6, 0), Eigen::Vector3d(8.5, 6, 3)});
  scene.boxes.push_back({Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(-4, -4, 1.5)});
  const SensorModel sensor = SensorModel::uniform(32, 10 * kDeg, -25 * kDeg, 720);
  const Scan scan = testing::simulate_scan(scene, sensor, sensor_at(1.0), 0.0);
  const RangeImage img = project_to_range_image(scan, sensor);
  const Segmentation seg = segment(img, SegmentationConfig{});
  int ground_true = 0, ground_hit = 0, obstacle_true = 0, obstacle_as_ground = 0;
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      if (!img.valid(r, c)) continue;
      const auto k = static_cast<size_t>(img.index(r, c));
      const double z_world = img.points[k].z() + 1.0;
      if (z_world < 0.01) {
        ++ground_true;
        ground_hit += seg.label[k] == PixelLabel::kGround;
      } else if (z_world > 0.15) {
        ++obstacle_true;
        obstacle_as_ground += seg.label[k] == PixelLabel::kGround;
      }
    }
  }
  ASSERT_GT(ground_true, 1000);
  ASSERT_GT(obstacle_true, 200);
  EXPECT_GT(static_cast<double>(ground_hit) / ground_true, 0.95);
  EXPECT_LT(static_cast<double>(obstacle_as_ground) / obstacle_true, 0.02);
  EXPECT_GE(seg.clusters_kept, 3);  // wall, post, box
}

TEST(Segmentation, SmallClustersDroppedPostsKept) {
  // A thin post (tall, few columns) is kept by the multi-row rule; a floating leaf-sized
  // blob hit by one beam only is dropped.
  Scene scene;
  scene.has_ground = false;
  scene.cylinders.push_back({5.0, 0.0, 0.05, -1.0, 2.0});     // post: ~1 column, many rows
  scene.boxes.push_back({Eigen::Vector3d(6, 3, 0.95), Eigen::Vector3d(6.1, 3.1, 1.05)});  // leaf
  const SensorModel sensor = SensorModel::uniform(32, 15 * kDeg, -15 * kDeg, 720);
  const Scan scan = testing::simulate_scan(scene, sensor, sensor_at(0.0), 0.0);
  const RangeImage img = project_to_range_image(scan, sensor);
  const Segmentation seg = segment(img, SegmentationConfig{});
  int post_kept = 0, post_total = 0, leaf_kept = 0, leaf_total = 0;
  for (size_t k = 0; k < img.range_m.size(); ++k) {
    if (img.range_m[k] <= 0) continue;
    const bool is_post = img.points[k].y() < 1.0;
    (is_post ? post_total : leaf_total)++;
    if (seg.label[k] == PixelLabel::kCluster) (is_post ? post_kept : leaf_kept)++;
  }
  ASSERT_GT(post_total, 5);
  ASSERT_GT(leaf_total, 0);
  EXPECT_EQ(post_kept, post_total);
  EXPECT_EQ(leaf_kept, 0);
  EXPECT_GE(seg.clusters_dropped, 1);
}

}  // namespace
}  // namespace orchard::mapping
