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
  double answer_wall_s = 0.0;   ///< PLAN_REQUEST sent -> PLANNER_STATUS answered (wall) [s]
  double path_wall_s = 0.0;     ///< PLANNER_STATUS -> the path whole at the mission (wall) [s]
  std::size_t path_chunks = 0;  ///< PATH_CHUNK datagrams of the path the mission received
  std::size_t path_bytes = 0;   ///< their bytes on the wire
  std::string smoothing_failed; ///< non-empty: the smoothed route failed so (comb route used)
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
  /// Lockstep (--fast) only: the SIM_CLOCK tick START was sent on (the simulator held there),
  /// its simulated time since the first tick, and whether it is the planned tick (false: the
  /// controller held the path only later, so START went on a later tick; the run is then not
  /// reproducible tick for tick).
  int64_t start_tick = 0;
  double start_sim_s = 0.0;
  bool start_on_planned_tick = false;
};

/// Lockstep START: the simulator (orchard-sim --lockstep-gate orchard-mission) is held at
/// `hold_tick` by the mission's gate; START goes once it is held there and the controller
/// holds the path whole, then the gate opens. Two runs of one seed then start on the same tick.
struct SimStart {
  int64_t hold_tick = 0;     ///< 0: real time (START on the wall clock, as soon as possible)
  std::chrono::seconds timeout{120};  ///< longest wait for the hold and the path (wall)
};

/// The mission's client name on SIM_CLOCK_ACK (orchard-sim --lockstep-gate).
inline constexpr const char* kMissionClockClient = "orchard-mission";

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
                     const std::function<bool()>& stop, const SimStart& sim_start = {});
  /// Lockstep: lets the simulator advance up to `tick` (SIM_CLOCK_ACK as kMissionClockClient;
  /// re-sent every half second while the link spins, in case a datagram is lost).
  void release_clock(int64_t tick);
  /// Waits until CONTROLLER_STATUS says the controller holds `path_id` whole. Lockstep: the
  /// controller publishes its status on simulated time, so with `creep_up_to_tick` > 0 the
  /// clock is let on one tick every 10 ms of wall time meanwhile (no further than that tick).
  bool wait_controller_holds(int64_t path_id, std::chrono::seconds timeout,
                             int64_t creep_up_to_tick = 0);
  /// Newest SIM_CLOCK tick seen (0: none).
  int64_t sim_tick() const;
  /// Wall seconds from the planner's answer to the first CONTROLLER_STATUS saying the
  /// controller holds that path whole; < 0 while it does not.
  double controller_delivery_s() const;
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
