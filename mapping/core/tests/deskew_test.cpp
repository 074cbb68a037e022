#include "mapping/core/odometry.hpp"
#include "mapping/core/testing/synthetic_scene.hpp"

#include <gtest/gtest.h>

namespace orchard::mapping {
namespace {

TEST(Deskew, MovingSensorPointsReturnToTheStartFrame) {
  // Four walls around the sensor; it moves 0.2 m in one sweep (2 m/s at 10 Hz) and yaws.
  testing::Scene scene;
  scene.has_ground = false;
  scene.boxes.push_back({Eigen::Vector3d(10, -20, -5), Eigen::Vector3d(11, 20, 5)});
  scene.boxes.push_back({Eigen::Vector3d(-11, -20, -5), Eigen::Vector3d(-10, 20, 5)});
  scene.boxes.push_back({Eigen::Vector3d(-20, 10, -5), Eigen::Vector3d(20, 11, 5)});
  scene.boxes.push_back({Eigen::Vector3d(-20, -11, -5), Eigen::Vector3d(20, -10, 5)});
  const SensorModel sensor = SensorModel::uniform(16, 0.2, -0.2, 512);
  const Eigen::Vector3d v(2.0, 0.5, 0.0);
  const Scan moving =
      testing::simulate_scan(scene, sensor, Eigen::Isometry3d::Identity(), 0.0, 0.0, 1, v);
  ASSERT_GT(moving.points_lidar.size(), 5000u);
  Eigen::Isometry3d T_start_end = Eigen::Isometry3d::Identity();
  T_start_end.translation() = v * sensor.scan_period_s;
  const Scan fixed = deskew(moving, T_start_end, sensor.scan_period_s);
  // Every deskewed point must lie on a wall face (|x| = 10 or |y| = 10) in the start frame.
  auto wall_error = [](const Eigen::Vector3f& p) {
    return std::min(std::abs(std::abs(p.x()) - 10.f), std::abs(std::abs(p.y()) - 10.f));
  };
  double raw_max = 0.0, fixed_max = 0.0;
  for (size_t i = 0; i < fixed.points_lidar.size(); ++i) {
    raw_max = std::max(raw_max, static_cast<double>(wall_error(moving.points_lidar[i])));
    fixed_max = std::max(fixed_max, static_cast<double>(wall_error(fixed.points_lidar[i])));
  }
  EXPECT_GT(raw_max, 0.1);     // the distortion is real
  EXPECT_LT(fixed_max, 1e-3);  // and deskew removes it
  // Without per-point times the scan comes back unchanged.
  Scan no_time = moving;
  no_time.time_s.clear();
  EXPECT_EQ(deskew(no_time, T_start_end, 0.1).points_lidar, no_time.points_lidar);
}

}  // namespace
}  // namespace orchard::mapping
