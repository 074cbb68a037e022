#pragma once
// Private to mapping/core: the state shared by slam_pipeline.cpp and slam_finish.cpp.

#include "mapping/core/slam_pipeline.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace orchard::mapping {

struct SlamPipeline::Impl {
  Impl(SlamConfig c, const common::Clock& clk)
      : cfg(std::move(c)),
        clock(&clk),
        odom(cfg.odometry),
        backend(back_end_params(cfg), clk),
        seed_track(cfg.gnss_seed, GnssMount{cfg.antenna_base_m, cfg.heading_offset_rad}) {}

  static BackEndParams back_end_params(const SlamConfig& c) {
    BackEndParams p;
    p.backend = c.backend;
    p.local_map_keyframes = c.mapping.local_map_keyframes;
    p.local_map_voxel_m = c.mapping.local_map_voxel_m;
    p.keyframe_voxel_m = c.mapping.keyframe_voxel_m;
    p.matcher = c.mapping.matcher;
    p.descriptor = c.descriptor;
    p.T_base_lidar = c.T_base_lidar;
    p.enable_loop_closure = c.enable_loop_closure;
    p.loop = c.loop;
    p.graph = c.graph;
    p.ground_tilt = c.ground_tilt;
    return p;
  }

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
  /// The back end's latest local map (null until the first result is applied).
  std::shared_ptr<const NdtIcpMatcher> matcher;
  int matcher_keyframe = -1;  ///< the newest keyframe in it
  BackEnd backend;
  /// The front end's estimates (its map frame) of the last keyframe and of the keyframes whose
  /// results are outstanding: a result's correction moves them all.
  int last_keyframe = -1;
  Eigen::Isometry3d T_map_last_keyframe = Eigen::Isometry3d::Identity();
  std::map<int, Eigen::Isometry3d> outstanding_keyframes;
  std::vector<GnssFix> gnss;
  GnssTrack seed_track;  ///< accepted fixes near the sweeps (the registration's seed)
  /// The last processed frame: its stamp and its RTK base pose when the fixes gave one.
  double stamp_last_s = 0.0;
  std::optional<Eigen::Isometry3d> T_enu_base_last;
  std::optional<Eigen::Isometry3d> T_enu_base_current;  ///< of the frame being processed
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
    bool seeded = false;       ///< the prediction was the RTK motion
  };
  /// The prediction for this sweep: the RTK motion since the last frame when both have a base
  /// pose from the fixes, else constant velocity (counted either way).
  Motion predict(double stamp_s, FrameReport& rep);
  /// Range image, segmentation, features; a skip reason when the scan is unusable.
  std::string front_end(const Scan& scan, FrontEnd& out, FrameReport& rep) const;
  /// Feature odometry against the previous scan from the prediction, gated by it.
  Motion odometry_step(const FeatureSet& features, Motion prediction);
  /// NDT-ICP against the local map from the predicted pose; updates the velocity.
  Eigen::Isometry3d scan_to_map(const PointCloud& points, const Motion& motion, FrameReport& rep);
  /// A new keyframe when far enough from the last: handed to the back end.
  void keyframe_step(double stamp_s, const PointCloud& points, const Eigen::Isometry3d& T_map_curr,
                     FrameReport& rep);
  /// At a frame boundary: the back end's due results (corrections, local map) applied.
  void apply_back_end(FrameReport& rep);
  int add_gnss_factors();
  /// Attitude factors levelling each keyframe onto the ground at the keyframes around it.
  int add_tilt_factors();
};

}  // namespace orchard::mapping
