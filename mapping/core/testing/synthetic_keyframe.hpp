#pragma once
/// Test helper (header-only, not installed): loop-closure keyframes scanned in the synthetic
/// scene at a known true pose, carrying an estimated pose that may differ from it (drift).

#include <Eigen/Geometry>

#include "mapping/core/descriptor.hpp"
#include "mapping/core/loop_closure.hpp"
#include "mapping/core/testing/synthetic_scene.hpp"
#include "mapping/core/voxel.hpp"

#include <vector>

namespace orchard::mapping::testing {

/// A LiDAR pose 1 m above the ground at (x, y) with heading yaw [m, m, rad].
inline Eigen::Isometry3d lidar_pose(double x_m, double y_m, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x_m, y_m, 1.0);
  return T;
}

/// Keyframe `id` at `stamp_s`: a 32-beam scan of `scene` from `T_true` (voxelised 0.2 m), its
/// place descriptor (ground at z = 0), and `T_estimate` as the graph's estimate.
inline Keyframe scan_keyframe(const Scene& scene, int id, double stamp_s,
                              const Eigen::Isometry3d& T_true,
                              const Eigen::Isometry3d& T_estimate) {
  const SensorModel sensor = SensorModel::uniform(32, 0.3, -0.4, 720);
  Keyframe kf;
  kf.id = id;
  kf.stamp_s = stamp_s;
  kf.T_map_lidar = T_estimate;
  kf.points_lidar =
      voxel_downsample(simulate_scan(scene, sensor, T_true, stamp_s).points_lidar, 0.2);
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation().z() = 1.0;  // descriptor frame: ground at z = 0
  kf.descriptor = make_descriptor(transform_points(kf.points_lidar, up), DescriptorConfig{});
  return kf;
}

/// What the loop-closure fixtures share: the 6-row, 60 m synthetic vineyard, keyframes scanned
/// in it, and the true pose of every keyframe made (by id).
class VineyardKeyframes {
 protected:
  VineyardKeyframes() : scene_(vineyard_scene(6, 60.0)) {}

  Keyframe keyframe(int id, double stamp_s, const Eigen::Isometry3d& T_true,
                    const Eigen::Isometry3d& T_estimate) const {
    return scan_keyframe(scene_, id, stamp_s, T_true, T_estimate);
  }

  Scene scene_;
  std::vector<Eigen::Isometry3d> true_;
};

}  // namespace orchard::mapping::testing
