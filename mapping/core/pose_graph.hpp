#pragma once
/// Pose graph (pipeline step 7) over MRPT's graph SLAM (sparse Levenberg-Marquardt):
/// odometry and loop edges between keyframes, and RTK position factors tying keyframes to ENU.

#include "mapping/core/types.hpp"

#include <memory>

namespace orchard::mapping {

struct PoseGraphConfig {
  double odom_sigma_translation_m = 0.05;   ///< between consecutive keyframes [m]
  double odom_sigma_rotation_rad = 0.005;   ///< [rad]
  double loop_sigma_translation_m = 0.1;    ///< loop constraints [m]
  double loop_sigma_rotation_rad = 0.01;    ///< [rad]
  double gnss_rotation_sigma_rad = 10.0;    ///< RTK factors do not constrain rotation [rad]
  int max_iterations = 100;
  int gnss_relinearisations = 3;            ///< outer passes re-deriving RTK factor rotations
};

struct PoseGraphReport {
  bool ok = false;
  int iterations = 0;
  double initial_error = 0.0;   ///< sum of squared Mahalanobis edge errors before
  double final_error = 0.0;     ///< ... and after optimisation
  int nodes = 0;
  int edges = 0;
};

/// Nodes are keyframe poses T_map_lidar. Node 0 is fixed unless position factors exist, in
/// which case a fixed ENU anchor holds the graph and every keyframe may move.
class PoseGraph {
 public:
  explicit PoseGraph(PoseGraphConfig cfg = {});
  ~PoseGraph();
  PoseGraph(PoseGraph&&) noexcept;
  PoseGraph& operator=(PoseGraph&&) noexcept;

  /// Adds a node with its initial estimate; returns its id (0, 1, 2, ...).
  int add_node(const Eigen::Isometry3d& T_map_lidar);
  /// Relative-pose edge: T_i_j is node j's pose in node i's frame.
  void add_odometry(int i, int j, const Eigen::Isometry3d& T_i_j);
  void add_loop(int i, int j, const Eigen::Isometry3d& T_i_j);
  /// RTK factor: the antenna at `lever_lidar_m` (antenna position in node's LiDAR frame) was
  /// measured at p_enu_m with 1-sigma std_enu_m.
  void add_position(int node, const Eigen::Vector3d& p_enu_m, const Eigen::Vector3d& std_enu_m,
                    const Eigen::Vector3d& lever_lidar_m);
  /// Attitude factor (with position factors only: it ties the node to the ENU anchor): the
  /// node's rotation was measured as R_map_lidar, with information `info_lidar` on the rotation
  /// error in the node's LiDAR frame (3x3, [1/rad^2]; zero rows leave an axis free).
  void add_attitude(int node, const Eigen::Matrix3d& R_map_lidar, const Eigen::Matrix3d& info_lidar);
  void set_pose(int node, const Eigen::Isometry3d& T_map_lidar);
  PoseGraphReport optimize();
  Eigen::Isometry3d pose(int node) const;
  int size() const;
  int loop_edges() const;
  int position_factors() const;
  int attitude_factors() const;

 private:
  struct Impl;
  PoseGraphConfig cfg_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard::mapping
