#pragma once
/// Online mapping over LCM: LIDAR_POINTS and GNSS_FIX in; SLAM_POSE per frame, MAPPER_STATUS
/// and the grid as GRID_CHUNK (lcm_adapt/grid_chunks.hpp) periodically out. Stops on the stop flag, after max_frames or duration.

#include <atomic>
#include <string>

#include "mapping/app/mapper_config.hpp"

namespace orchard::mapping::app {

struct OnlineOptions {
  std::string out_dir;          ///< when set, the final map, trajectories and grid go here
  long max_frames = 0;          ///< stop after this many frames (0: no limit)
  double duration_s = 0.0;      ///< stop after this long (0: no limit) [s]
  bool sim_clock = false;       ///< stamp status and grids with SIM_CLOCK time (simulation only)
  /// GRID_CHUNK is signed with this key (lcm_adapt/signing.hpp, link kLinkMapper); when it is
  /// unusable the grid goes out unsigned (the planner refuses it) and the reason is logged.
  std::string key_file = "/etc/orchard/lcm.key";
  bool insecure = false;        ///< send GRID_CHUNK unsigned without complaint (bench only)
};

struct OnlineResult {
  long frames = 0;
  long frames_dropped = 0;      ///< queue overflow
  long frames_bad = 0;          ///< malformed or empty messages
  long poses_published = 0;
  long grids_published = 0;
  /// Wall time of the sweep thread per processed frame (FrameReport::total_ms) [ms].
  double frame_ms_p50 = 0.0, frame_ms_p99 = 0.0, frame_ms_max = 0.0;
  /// From a LIDAR_POINTS message's arrival to its pose being published [ms] (queueing
  /// included: the lag a consumer of SLAM_POSE sees on top of the sweep itself).
  double lag_ms_p50 = 0.0, lag_ms_p99 = 0.0, lag_ms_max = 0.0;
};

/// Runs until `stop` becomes true (signal handler), or a limit is reached. Throws
/// std::runtime_error when LCM cannot be initialised on the configured URL.
OnlineResult run_online(const MapperConfig& cfg, const OnlineOptions& options,
                        const std::atomic<bool>& stop);

}  // namespace orchard::mapping::app
