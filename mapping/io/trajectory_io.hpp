#pragma once
/// Trajectory files: KITTI (3x4 row-major pose per line) and TUM (t x y z qx qy qz qw).

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace orchard::mapping::io {

struct StampedPose {
  double stamp_s = 0.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
};

/// Writes the KITTI format through a temporary file; throws std::runtime_error naming it.
void write_kitti_trajectory(const std::string& path, const std::vector<StampedPose>& poses);
/// Writes the TUM RGB-D format through a temporary file; throws std::runtime_error naming it.
void write_tum_trajectory(const std::string& path, const std::vector<StampedPose>& poses);
/// Reads a TUM file (comment lines '#'); throws std::runtime_error naming file and line.
std::vector<StampedPose> read_tum_trajectory(const std::string& path);

}  // namespace orchard::mapping::io
