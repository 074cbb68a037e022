#pragma once
/// The whole SLAM pipeline (improved LeGO-LOAM): range image, ground and clusters, features,
/// scan-to-scan odometry with deskew, NDT-ICP scan-to-map, keyframes, loop closure, pose graph
/// with optional RTK factors. One scan in, one pose out; finish() gives the optimised result.
/// Keyframes, loop search, the pose graph and the local map live in the back end
/// (back_end.hpp), by default on a thread of its own.

#include "mapping/core/back_end.hpp"
#include "mapping/core/features.hpp"
#include "mapping/core/gnss_seed.hpp"
#include "mapping/core/loop_closure.hpp"
#include "mapping/core/odometry.hpp"
#include "mapping/core/pose_graph.hpp"
#include "mapping/core/registration.hpp"
#include "mapping/core/segmentation.hpp"

#include "common/clock.hpp"

#include <memory>
#include <string>
#include <vector>

namespace orchard::mapping {

struct MappingConfig {
  bool enable_scan_to_map = true;       ///< NDT-ICP against the local map
  int local_map_keyframes = 20;         ///< recent keyframes in the local map
  double local_map_voxel_m = 0.3;       ///< local map downsampling [m]
  double keyframe_distance_m = 1.0;     ///< new keyframe after this travel [m]
  double keyframe_angle_rad = 0.1745;   ///< ... or this rotation (10 deg) [rad]
  double keyframe_voxel_m = 0.1;        ///< stored keyframe cloud downsampling [m]
  double global_map_voxel_m = 0.1;      ///< global map downsampling [m]
  double max_scan_to_map_fitness_m2 = 1.0;  ///< worse matches fall back to odometry [m^2]
  /// Gates against the prediction (per scan): odometry vs constant velocity, scan-to-map vs
  /// odometry. Beyond them the step is taken as a slide along repetitive rows or a divergence.
  double max_step_deviation_m = 0.25;       ///< [m]
  double max_step_deviation_rad = 0.1;      ///< [rad]
  NdtIcpConfig matcher;
};

struct SlamConfig {
  SensorModel sensor = SensorModel::kitti_hdl64e();
  Eigen::Isometry3d T_base_lidar = Eigen::Isometry3d::Identity();  ///< LiDAR on the robot
  Eigen::Vector3d antenna_base_m = Eigen::Vector3d::Zero();  ///< RTK antenna lever arm [m]
  double heading_offset_rad = 0.0;      ///< antenna baseline minus chassis axis (CCW) [rad]
  bool deskew = true;                   ///< uses Scan::time_s when present
  SegmentationConfig segmentation;
  FeatureConfig features;
  OdometryConfig odometry;
  MappingConfig mapping;
  DescriptorConfig descriptor;
  bool enable_loop_closure = true;
  LoopClosureConfig loop;
  PoseGraphConfig graph;
  BackEndConfig backend;
  double gnss_max_time_offset_s = 0.15; ///< fix used for a keyframe within this time [s]
  int gnss_min_quality = 4;             ///< worst GGA quality used (4 = RTK fixed only; 5 + float)
  /// Each sweep's initial guess (odometry, scan-to-map) from the RTK poses around it, where
  /// fixes are near; constant velocity otherwise (and without fixes: LiDAR only).
  GnssSeedConfig gnss_seed;
  /// With RTK, the finish levels each keyframe onto the ground at the keyframes around it
  /// (attitude factors; ground_tilt.hpp): nothing else observes roll.
  GroundTiltConfig ground_tilt;
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// What happened to one scan.
struct FrameReport {
  int frame = 0;
  double stamp_s = 0.0;
  bool ok = false;                      ///< false: skipped (see skip_reason)
  std::string skip_reason;              ///< "empty_scan", "too_few_features", ...
  Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();
  bool keyframe = false;               ///< a keyframe was handed to the back end
  bool keyframe_deferred = false;      ///< one was due but the back end's queue was full
  bool loop_closed = false;            ///< a back-end result applied here closed a loop
  bool scan_to_map_used = false;
  bool seeded_from_gnss = false;        ///< the guess was the RTK motion (else constant velocity)
  int local_map_keyframe = -1;          ///< newest keyframe of the local map in use (-1: none)
  int input_points = 0;
  int invalid_points = 0;               ///< NaN / inf / out of range
  int edge_features = 0;
  int planar_features = 0;
  double odometry_ms = 0.0;             ///< projection + segmentation + features + odometry
  double mapping_ms = 0.0;              ///< NDT-ICP scan-to-map
  double loop_ms = 0.0;                 ///< back-end work of the results applied here
  double backend_wait_ms = 0.0;         ///< waited for a due back-end result (in total_ms)
  double total_ms = 0.0;
  std::string notice;                   ///< a degradation the back end reports, else empty
};

struct TrajectoryPose {
  double stamp_s = 0.0;
  Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_map_base = Eigen::Isometry3d::Identity();
};

struct SlamStats {
  int frames = 0;
  int frames_skipped = 0;
  int odometry_rejected = 0;            ///< odometry failed or left the gate: prediction used
  int scan_to_map_rejected = 0;         ///< scan-to-map failed or left the gate
  int seeded_from_gnss = 0;             ///< frames whose guess was the RTK motion
  int seeded_constant_velocity = 0;     ///< frames (after the first) guessed at constant velocity
  std::map<std::string, int> skipped;   ///< reason -> count
  int keyframes = 0;
  int keyframes_deferred = 0;           ///< keyframes not made: back-end queue full
  int backend_waits = 0;                ///< frames that waited for a due back-end result
  double backend_wait_ms = 0.0;         ///< ... in all [ms]
  BackEndStats backend;                 ///< work per keyframe, memory budget
  LoopStats loops;
  int gnss_factors = 0;
  int tilt_factors = 0;                 ///< keyframes levelled onto the ground around them
  double tilt_correction_mean_rad = 0.0;  ///< mean |correction| of those [rad]
  double tilt_correction_max_rad = 0.0;
  std::map<std::string, int> tilt_refused;  ///< reason -> keyframes without a tilt factor
  PoseGraphReport graph;                ///< the final optimisation
  std::vector<double> frame_total_ms;   ///< per processed frame
  std::vector<double> frame_odometry_ms;
};

struct SlamResult {
  std::vector<Keyframe> keyframes;           ///< optimised poses, clouds in the LiDAR frame
  std::vector<TrajectoryPose> trajectory;    ///< every processed frame, corrected
  PointCloud map_points;                     ///< global map, map frame, voxel-filtered [m]
  bool georeferenced = false;                ///< map frame is the ENU datum frame (RTK)
  SlamStats stats;
};

/// The keyframes' clouds in the map frame, one centroid per `voxel_m` voxel (voxel_m <= 0:
/// every point), voxelised keyframe by keyframe: the drive's points are never all held at once.
PointCloud global_map(const std::vector<Keyframe>& keyframes, double voxel_m);

class SlamPipeline {
 public:
  /// `clock` times the stages (FrameReport::*_ms, SlamStats::frame_*_ms); it must outlive the
  /// pipeline. The core never reads a clock itself.
  SlamPipeline(SlamConfig cfg, const common::Clock& clock);
  ~SlamPipeline();
  SlamPipeline(const SlamPipeline&) = delete;
  SlamPipeline& operator=(const SlamPipeline&) = delete;

  /// Processes one sweep (scans in time order). Bad input is skipped and counted.
  FrameReport process(const Scan& scan);
  /// An RTK fix (any order relative to scans); used as position factors in finish().
  void add_gnss(const GnssFix& fix);
  /// Keyframes the back end has taken so far (current estimates; a copy), e.g. for an
  /// online grid.
  std::vector<KeyframePose> keyframe_poses() const;
  /// What finish() does about the global map cloud.
  enum class MapCloud { kBuild, kLeaveToCaller };
  /// Stops the back end once every keyframe is taken, runs the final optimisation (with RTK
  /// factors when fixes exist) and builds the map (or leaves map_points empty for the caller
  /// to build with global_map(), e.g. after it has freed what it held for the grid). Call once,
  /// last.
  SlamResult finish(MapCloud map = MapCloud::kBuild);
  const SlamConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard::mapping
