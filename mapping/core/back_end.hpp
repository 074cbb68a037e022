#pragma once
/// The SLAM back end: the keyframe store, loop search, pose graph and the local map the front
/// end matches against, on a thread of its own (as LeGO-LOAM and LIO-SAM split odometry from
/// mapping), so the thread that takes sweeps never waits for them.
///
/// Hand-off: the front end submits a keyframe (a bounded number may be outstanding); the back
/// end adds it to the graph, searches a loop, optimises on a loop, rebuilds the local map and
/// hands back a result: the keyframe's pose in the back end's map frame and a matcher ready for
/// align(). A keyframe made at frame f has its result applied at the start of frame
/// f + apply_after_frames. With wait_for_results the front end waits there for a late result,
/// so the output is the same whether the back end runs threaded or inline (offline `map`);
/// without it (online) a result is applied at the first frame boundary after it is ready.

#include "mapping/core/ground_tilt.hpp"
#include "mapping/core/loop_closure.hpp"
#include "mapping/core/pose_graph.hpp"
#include "mapping/core/registration.hpp"
#include "mapping/core/voxel_cap.hpp"

#include "common/clock.hpp"

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace orchard::mapping {

struct BackEndConfig {
  bool threaded = true;                 ///< own thread; false: the work runs inside submit()
  int apply_after_frames = 2;           ///< a keyframe's result is applied this many frames on
  bool wait_for_results = true;         ///< deterministic: a late result is waited for
  int max_outstanding_keyframes = 4;    ///< submitted, result not yet applied; more: deferred
  int thread_nice = 5;                  ///< added niceness of the back-end thread (Linux)
  /// A loop that moves the current keyframe by less than both of these (translation and
  /// rotation of the loop's measurement against the graph's estimate) adds its edges to the
  /// graph without optimising it now; the next loop that moves more, the max_deferred_loops-th
  /// deferred loop, or the finish optimises them with the rest. Beside a lane already mapped
  /// (and with RTK-seeded sweeps) nearly every keyframe closes a loop of a few centimetres,
  /// and optimising the whole graph for each was the back end's cost. 0 and 0: every loop.
  double optimise_min_correction_m = 0.05;   ///< [m]
  double optimise_min_correction_rad = 0.01; ///< [rad]
  int max_deferred_loops = 25;
  /// Keyframe clouds held for loops and the final map [MB]; when exceeded, every stored cloud
  /// is re-voxelised at twice the voxel side (at most max_coarsenings times). 0: unbounded.
  double keyframe_memory_budget_mb = 0.0;
  int max_coarsenings = 4;
  /// A keyframe leaving the local-map window keeps only the points whose map voxel is not yet
  /// full (KISS-ICP style): the store grows with the area, not the drive. The window itself is
  /// never capped, so scan-to-map matching sees every point of its keyframes.
  VoxelCapConfig store_cap;
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// What the back end needs of the pipeline's configuration.
struct BackEndParams {
  BackEndConfig backend;
  int local_map_keyframes = 20;
  double local_map_voxel_m = 0.3;
  double keyframe_voxel_m = 0.1;
  NdtIcpConfig matcher;
  DescriptorConfig descriptor;
  Eigen::Isometry3d T_base_lidar = Eigen::Isometry3d::Identity();
  bool enable_loop_closure = true;
  LoopClosureConfig loop;
  PoseGraphConfig graph;
  GroundTiltConfig ground_tilt;  ///< enabled: each keyframe keeps its scan's ground heights
};

/// A keyframe handed over by the front end.
struct KeyframeJob {
  int id = 0;                 ///< 0, 1, 2, ... in submission order
  int frame = 0;              ///< the front end's frame number that made it
  double stamp_s = 0.0;
  /// The front end's estimate (its map frame) and the motion since the previous keyframe.
  Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_prev_curr = Eigen::Isometry3d::Identity();
  PointCloud points_lidar;    ///< deskewed scan, LiDAR frame [m]
};

/// The back end's answer to one keyframe.
struct BackEndResult {
  int keyframe = 0;
  int due_frame = 0;          ///< applied at the start of this frame (or later)
  Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();  ///< back end's estimate
  bool loop_closed = false;   ///< a loop was closed and the graph optimised (poses moved)
  std::shared_ptr<const NdtIcpMatcher> matcher;  ///< the local map around the keyframe
  int local_map_points = 0;
  double work_ms = 0.0;       ///< back-end time for this keyframe (the injected clock)
  std::string notice;         ///< a degradation to report (memory budget), else empty
};

struct KeyframePose {
  int id = 0;
  double stamp_s = 0.0;
  Eigen::Isometry3d T_map_lidar = Eigen::Isometry3d::Identity();
};

struct BackEndStats {
  int keyframes = 0;
  double keyframe_voxel_m = 0.0;        ///< current voxel side of the stored clouds [m]
  int coarsenings = 0;                  ///< times the store was re-voxelised for the budget
  double keyframe_store_mb = 0.0;       ///< stored keyframe clouds now [MB]
  double keyframe_store_peak_mb = 0.0;
  double ground_samples_mb = 0.0;       ///< the keyframes' ground heights (tilt check) [MB]
  int loop_optimisations = 0;           ///< graph optimisations on a loop (not the finish's)
  int loops_deferred = 0;               ///< loops whose edges waited for a later optimisation
  std::int64_t cap_dropped_points = 0;  ///< points not stored: their map voxel was full
  std::int64_t cap_points = 0;          ///< points admitted by the cap (archived keyframes)
  std::size_t cap_voxels = 0;           ///< map voxels the cap counts
  double cap_index_mb = 0.0;            ///< memory of those counts [MB]
  std::vector<double> work_ms;          ///< per keyframe
  std::vector<std::string> notices;
};

class BackEnd {
 public:
  /// `clock` times the work (read from the back-end thread: it must be safe to read from two
  /// threads, as common::SteadyClock and SimClock are) and must outlive the back end.
  BackEnd(BackEndParams params, const common::Clock& clock);
  ~BackEnd();
  BackEnd(const BackEnd&) = delete;
  BackEnd& operator=(const BackEnd&) = delete;

  /// Front end: false when max_outstanding_keyframes are outstanding (the keyframe is not
  /// taken; try again on a later frame). Never waits for the back end's work.
  bool can_submit() const { return outstanding_ < params_.backend.max_outstanding_keyframes; }
  void submit(KeyframeJob job);
  /// Front end, at the start of `frame`: the results due by then, in keyframe order. Waits
  /// for a due result not yet ready when wait_for_results is set.
  std::vector<BackEndResult> take_due(int frame, double* waited_ms);
  int outstanding() const { return outstanding_; }

  /// The keyframes' current estimates (a copy; any thread).
  std::vector<KeyframePose> poses() const;

  /// Finishes every submitted keyframe and stops the thread; afterwards the state below is
  /// the caller's (no thread touches it). Idempotent.
  void drain();
  std::vector<Keyframe>& keyframes() { return keyframes_; }
  PoseGraph& graph() { return graph_; }
  const LoopDetector& loops() const { return loops_; }
  const BackEndStats& stats() const { return stats_; }
  PoseGraphReport last_loop_report() const { return last_report_; }

 private:
  BackEndResult work(KeyframeJob job);
  void run_thread();
  void add_keyframe(const KeyframeJob& job);
  bool close_loops();
  std::string keep_within_budget();
  void cap_archived_keyframes();
  std::shared_ptr<const NdtIcpMatcher> local_map(int* points) const;

  BackEndParams params_;
  const common::Clock* clock_;
  // Back-end state (the thread's while it runs, the caller's after drain()).
  std::vector<Keyframe> keyframes_;
  LoopDetector loops_;
  PoseGraph graph_;
  BackEndStats stats_;
  PoseGraphReport last_report_;
  double voxel_m_;
  VoxelPointCap cap_;
  std::size_t capped_keyframes_ = 0;  ///< keyframes [0, this) have passed the cap
  int deferred_loops_ = 0;            ///< loops added since the last optimisation
  // Front-end state.
  int outstanding_ = 0;
  std::deque<int> due_frames_;   ///< of the outstanding keyframes, in order
  // Shared, under mutex_.
  mutable std::mutex mutex_;
  std::condition_variable jobs_cv_, results_cv_;
  std::deque<KeyframeJob> jobs_;
  std::deque<BackEndResult> results_;
  std::vector<KeyframePose> poses_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace orchard::mapping
