#pragma once
// Private to mapping/core: the state shared by slam_pipeline.cpp and slam_finish.cpp.

#include "mapping/core/slam_pipeline.hpp"

#include <string>
#include <vector>

namespace orchard::mapping {

struct SlamPipeline::Impl {
  Impl(SlamConfig c, const common::Clock& clk)
      : cfg(std::move(c)), clock(&clk), odom(cfg.odometry), matcher(cfg.mapping.matcher),
        loops(cfg.loop), graph(cfg.graph) {}

  /// A processed frame, stored relative to its reference keyframe so that graph corrections
  /// carry over to the whole trajectory.
  struct FrameRecord {
    double stamp_s;
    int keyframe;
    Eigen::Isometry3d T_kf_lidar;
  };

  SlamConfig cfg;
  const common::Clock* clock;  ///< stage timings only (FrameReport::*_ms)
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
  /// The per-scan steps of process(), in order.
  struct FrontEnd {
    OrderedCloud cloud;
    FeatureSet features;
  };
  struct Motion {
    Eigen::Isometry3d T_prev_curr = Eigen::Isometry3d::Identity();  ///< odometry or prediction
    bool odometry_ok = false;  ///< odometry converged within the gate
  };
  /// Range image, segmentation, features; a skip reason when the scan is unusable.
  std::string front_end(const Scan& scan, FrontEnd& out, FrameReport& rep) const;
  /// Feature odometry against the previous scan, gated by the constant-velocity prediction.
  Motion odometry_step(const FeatureSet& features);
  /// NDT-ICP against the local map from the predicted pose; updates the velocity.
  Eigen::Isometry3d scan_to_map(const PointCloud& points, const Motion& motion, FrameReport& rep);
  /// A new keyframe when far enough from the last: loop search, graph, local map.
  void keyframe_step(double stamp_s, const PointCloud& points, const Eigen::Isometry3d& T_map_curr,
                     FrameReport& rep);
  void rebuild_local_map();
  void add_keyframe(double stamp_s, const PointCloud& points_lidar, const Eigen::Isometry3d& T);
  bool close_loops();
  void apply_graph();
  int add_gnss_factors();
};

}  // namespace orchard::mapping
