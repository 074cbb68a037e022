#pragma once
/// The mission runner's side of the LCM conversation with the planner and the controller:
/// request a plan, wait for the path, start the robot, watch it to the end.

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <vector>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "common/path.hpp"
#include "firmware_host/rt/loop_stats.hpp"

namespace orchard::mission {

struct PlanOutcome {
  bool success = false;
  std::string message;      ///< planner's summary or reason
  int64_t path_id = 0;
  double length_m = 0.0;
  int lanes_covered = 0;
  double max_abs_curvature_radpm = 0.0;
  double planning_time_s = 0.0;
  std::size_t samples = 0;  ///< samples in the PATH received
  int lanes_requested = 0;
  std::vector<std::pair<int, std::string>> skipped;  ///< lanes left out, and why
  std::string turn_summary;  ///< e.g. "40 u_turn, 2 bulb, 1 detour"
  int path_requests = 0;     ///< PATH_REQUESTs sent for chunks lost on the way
};

struct PlanRequestSpec {
  double start_x_m = 0.0, start_y_m = 0.0, start_yaw_rad = 0.0;
  int first_lane = 0;
  int last_lane = -1;       ///< -1: all lanes
  bool smooth = true;
  double speed_mps = 1.0;
};

struct DriveProgress {
  int state = 0;            ///< controller_status_t STATE_*
  std::string fault_text;
  double s_m = 0.0;         ///< latest TRACKING arc length
  double lateral_error_m = 0.0;
  double path_length_m = 0.0;
  double elapsed_s = 0.0;    ///< wall time since the start [s]
  double sim_s = 0.0;        ///< simulated time since the start (SIM_TRUTH stamps) [s]
};

struct DriveOutcome {
  bool finished = false;    ///< reached FINISHED
  std::string reason;       ///< why it ended otherwise
  DriveProgress last;
  /// The controller's own clock (CONTROLLER_STATUS stamps: SIM_CLOCK under --fast, the wall
  /// clock in real time) at its first FOLLOWING and its FINISHED status [us]; 0 if not seen.
  int64_t following_utime = 0, finished_utime = 0;
  int starts_sent = 0;      ///< CMD_STARTs sent (more than one: a START was lost or refused)
  int64_t heartbeats_sent = 0;
  /// Seconds from the first FOLLOWING to FINISHED on the controller's clock (-1: not both seen).
  double controller_drive_s() const {
    return following_utime > 0 && finished_utime >= following_utime
               ? static_cast<double>(finished_utime - following_utime) * 1e-6
               : -1.0;
  }
};

class MissionLink {
 public:
  /// `key_file`: signs PLAN_REQUEST and CONTROL_REQUEST as link kLinkMission with this key
  /// (lcm_adapt/signing.hpp; throws std::runtime_error naming the file if it is unusable);
  /// "" sends them unsigned (for an --insecure controller and planner).
  /// `sim_clock`: the drive runs on the simulator's SIM_CLOCK (orchard-mission --fast): START,
  /// its re-sends, the heartbeat and the drive's timeout are paced in simulated time and the
  /// requests stamped with it (refused, std::invalid_argument, on a URL that may leave the
  /// host); otherwise on the wall clock.
  explicit MissionLink(const std::string& lcm_url, const std::string& key_file = "",
                       bool sim_clock = false);
  ~MissionLink();

  /// Waits until the controller publishes CONTROLLER_STATUS.
  bool wait_controller_ready(std::chrono::seconds timeout);
  /// Sends PLAN_REQUEST (re-sent every second until answered) and waits for the status and
  /// the PATH with the announced id, asking for lost chunks on PATH_REQUEST. Gives up when
  /// `stop()` returns true (polled about every 100 ms; Ctrl-C while the planner works).
  PlanOutcome request_plan(const PlanRequestSpec& spec, std::chrono::seconds timeout,
                           const std::function<bool()>& stop = {});
  /// Sends CMD_START for the path and watches until FINISHED, a fault/e-stop, `stop()`
  /// returning true, or `timeout` on the drive's clock (SIM_CLOCK with `sim_clock`, else the
  /// wall). START is sent again only when a CONTROLLER_STATUS stamped 0.3 s or more after it
  /// still shows the robot not following (lost or refused), at most once a second of the
  /// drive's clock; once following, CMD_HEARTBEAT every 0.2 s of it. Nothing here holds the
  /// simulated clock. `progress` is called about once a second of wall time.
  DriveOutcome drive(int64_t path_id, std::chrono::seconds timeout,
                     const std::function<void(const DriveProgress&)>& progress,
                     const std::function<bool()>& stop);
  /// Sends CMD_STOP.
  void stop_robot();
  /// Loop timing from the latest CONTROLLER_STATUS.
  firmware::LoopStatsSummary loop_timing() const;
  /// Samples of the latest PATH [m].
  std::vector<Eigen::Vector2d> path_points() const;
  /// The latest path as assembled and CRC-checked (what the controller was given), if any.
  std::optional<common::Path> path() const;
  /// True positions from SIM_TRUTH, thinned to about one per 5 cm [m].
  const std::vector<Eigen::Vector2d>& truth_points() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard::mission
