#pragma once
/// Test helper (header-only, not installed): the pipeline set up for the synthetic scene's
/// 32-beam scans (testing/synthetic_scene.hpp) from a LiDAR 1 m above the base.

#include "mapping/core/slam_pipeline.hpp"

namespace orchard::mapping::testing {

inline SlamConfig synthetic_slam_config() {
  SlamConfig cfg;
  cfg.sensor = SensorModel::uniform(32, 0.3, -0.4, 512);
  cfg.T_base_lidar.translation() = Eigen::Vector3d(0, 0, 1.0);
  return cfg;
}

}  // namespace orchard::mapping::testing
