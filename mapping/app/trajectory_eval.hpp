#pragma once
/// Trajectory error against truth poses of the sensor (KITTI poses.txt, simulator truth).

#include <nlohmann/json.hpp>

#include <vector>

#include "mapping/core/slam_pipeline.hpp"

namespace orchard::mapping::app {

struct StampedTruth {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_map_sensor = Eigen::Isometry3d::Identity();
};

struct TrajectoryError {
  int matched = 0;               ///< estimated poses with a truth pose at the same stamp
  double rmse_direct_m = 0.0;    ///< position RMSE in the map frame as is [m]
  double rmse_aligned_m = 0.0;   ///< after the best rigid alignment (Umeyama, no scale) [m]
  double max_aligned_m = 0.0;    ///< [m]
  double distance_m = 0.0;       ///< truth path length [m]
  double drift_percent = 0.0;    ///< final aligned error / distance x 100
};

/// Matches poses by stamp (within 1 ms) and compares LiDAR positions.
TrajectoryError compare_trajectory(const std::vector<TrajectoryPose>& estimate,
                                   const std::vector<StampedTruth>& truth);
/// The same as JSON.
nlohmann::json trajectory_error(const std::vector<TrajectoryPose>& estimate,
                                const std::vector<StampedTruth>& truth);

}  // namespace orchard::mapping::app
