#pragma once
/// A recorded run as plain values (no LCM types): what the replay core works on. Times are
/// seconds since the first event of the log: each message's own utime when it agrees with
/// the logger's receive time within 1 s (one wall clock on one host), else the receive time.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/path.hpp"
#include "common/se2.hpp"
#include "firmware_host/rt/loop_stats.hpp"
#include "tools/eval/tracking_stats.hpp"

namespace orchard::replay {

/// DRIVE_CMD: the motion command the controller sent.
struct DriveSample {
  double t_s = 0.0;
  int64_t cycle = 0;
  double v_mps = 0.0;
  double omega_radps = 0.0;
  bool enabled = false;
  int8_t reason = 0;
};

/// GNSS_FIX: primary antenna position in the map frame; GST sigmas, the dual-antenna heading
/// and the ground speed only where the receiver gave them.
struct GnssSample {
  double t_s = 0.0;
  Eigen::Vector2d antenna_map_m{0.0, 0.0};  ///< east, north [m]
  int fix_quality = 0;                      ///< GGA quality (0 no fix, 4 RTK fixed)
  std::optional<Eigen::Vector2d> std_m;     ///< GST 1-sigma east, north [m]
  std::optional<double> yaw_enu_rad;        ///< dual-antenna heading, ENU [rad]
  std::optional<double> speed_mps;          ///< ground speed [m/s]
};

/// CHASSIS_STATE: motion reported by the chassis (track speeds, odometry).
struct ChassisSample {
  double t_s = 0.0;
  double v_mps = 0.0;
  double omega_radps = 0.0;
  double odom_left_m = 0.0;
  double odom_right_m = 0.0;
};

/// TRACKING: the controller's pure-pursuit state of one cycle.
struct TrackingSample {
  double t_s = 0.0;
  int64_t cycle = 0;
  int64_t path_id = 0;
  common::SegmentKind kind = common::SegmentKind::kRow;
  common::Se2 T_map_base{};  ///< the pose the cycle ran on
  double s_m = 0.0;
  double lateral_error_m = 0.0;
  double heading_error_rad = 0.0;
  double lookahead_m = 0.0;
  double curvature_cmd_radpm = 0.0;
  double integral_m_s = 0.0;
  double v_cmd_mps = 0.0;
  double omega_cmd_radps = 0.0;
};

/// CONTROLLER_STATUS: state and the loop's own timing summary.
struct StatusSample {
  double t_s = 0.0;
  int state = 0;
  std::string fault_text;
  firmware::LoopStatsSummary loop;
};

/// Everything a replay needs from one log.
struct RunLog {
  int64_t t0_us = 0;                    ///< logger time of the first event [us]
  std::map<int64_t, common::Path> paths;  ///< PATH messages by path_id (last one wins)
  std::vector<DriveSample> drive;
  std::vector<eval::TrajectorySample> truth;       ///< SIM_TRUTH
  std::vector<eval::TrajectorySample> robot_pose;  ///< ROBOT_POSE (controller's RTK estimate)
  std::vector<GnssSample> gnss;
  std::vector<ChassisSample> chassis;
  std::vector<TrackingSample> tracking;
  std::vector<StatusSample> status;
  std::map<std::string, int64_t> events_per_channel;
  std::vector<std::string> decode_errors;  ///< "at byte N: CHANNEL: why"

  /// The path the controller tracked (the id most TRACKING samples name), else the last PATH.
  const common::Path* tracked_path() const;
  /// Duration covered by the events [s].
  double duration_s() const;
};

}  // namespace orchard::replay
