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

struct LoopTiming {
  double rate_hz = 0.0;
  int64_t cycles = 0, overruns = 0;
  double jitter_p50_us = 0.0, jitter_p99_us = 0.0, jitter_max_us = 0.0;
  double compute_p50_us = 0.0, compute_p99_us = 0.0, compute_max_us = 0.0;
};

struct DriveOutcome {
  bool finished = false;    ///< reached FINISHED
  std::string reason;       ///< why it ended otherwise
  DriveProgress last;
};

class MissionLink {
 public:
  /// `key_file`: signs PLAN_REQUEST and CONTROL_REQUEST as link kLinkMission with this key
  /// (lcm_adapt/signing.hpp; throws std::runtime_error naming the file if it is unusable);
  /// "" sends them unsigned (for an --insecure controller and planner).
  explicit MissionLink(const std::string& lcm_url, const std::string& key_file = "");
  ~MissionLink();

  /// Waits until the controller publishes CONTROLLER_STATUS.
  bool wait_controller_ready(std::chrono::seconds timeout);
  /// Sends PLAN_REQUEST (re-sent every second until answered) and waits for the status and
  /// the PATH with the announced id.
  PlanOutcome request_plan(const PlanRequestSpec& spec, std::chrono::seconds timeout);
  /// Sends CMD_START for the path and watches until FINISHED, a fault/e-stop, `stop()`
  /// returning true, or the timeout of simulated time (SIM_TRUTH stamps: the wall clock in
  /// real time, SIM_CLOCK in lockstep). `progress` is called about once a second.
  DriveOutcome drive(int64_t path_id, std::chrono::seconds timeout,
                     const std::function<void(const DriveProgress&)>& progress,
                     const std::function<bool()>& stop);
  /// Sends CMD_STOP.
  void stop_robot();
  /// Loop timing from the latest CONTROLLER_STATUS.
  LoopTiming loop_timing() const;
  /// Samples of the latest PATH [m].
  std::vector<Eigen::Vector2d> path_points() const;
  /// True positions from SIM_TRUTH, thinned to about one per 5 cm [m].
  const std::vector<Eigen::Vector2d>& truth_points() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orchard::mission
