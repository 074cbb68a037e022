#pragma once
// Private to mapping/core: the state shared by slam_pipeline.cpp and slam_finish.cpp.

#include "mapping/core/slam_pipeline.hpp"

#include <vector>

namespace orchard::mapping {

struct SlamPipeline::Impl {
  explicit Impl(SlamConfig c)
      : cfg(std::move(c)), odom(cfg.odometry), matcher(cfg.mapping.matcher), loops(cfg.loop),
        graph(cfg.graph) {}

  /// A processed frame, stored relative to its reference keyframe so that graph corrections
  /// carry over to the whole trajectory.
  struct FrameRecord {
    double stamp_s;
    int keyframe;
    Eigen::Isometry3d T_kf_lidar;
  };

  SlamConfig cfg;
  FeatureOdometry odom;
  NdtIcpMatcher matcher;
  LoopDetector loops;
  PoseGraph graph;
  std::vector<Keyframe> keyframes;
  std::vector<GnssFix> gnss;
  std::vector<FrameRecord> frames;
  SlamStats stats;
  Eigen::Isometry3d T_map_last = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d velocity = Eigen::Isometry3d::Identity();  ///< last T_prev_curr
  bool started = false;
  bool velocity_known = false;  ///< a measured (not assumed) velocity exists
  int frame_counter = 0;

  /// True when b is finite and within the step gate of a.
  bool within_gate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) const {
    if (!b.matrix().allFinite()) return false;
    const Eigen::Isometry3d d = a.inverse() * b;
    return d.translation().norm() <= cfg.mapping.max_step_deviation_m &&
           Eigen::AngleAxisd(d.linear()).angle() <= cfg.mapping.max_step_deviation_rad;
  }
  void rebuild_local_map();
  void add_keyframe(double stamp_s, const PointCloud& points_lidar, const Eigen::Isometry3d& T);
  bool close_loops();
  void apply_graph();
  int add_gnss_factors();
};

}  // namespace orchard::mapping
