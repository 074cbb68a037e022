#pragma once
/// Re-scoring a recorded run: the Table 2 statistics (orchard::eval, the same function
/// orchard-eval uses) per segment kind, and the controller's loop timing as it reported it
/// (CONTROLLER_STATUS) and as the logger saw the commands arrive (DRIVE_CMD).

#include <string>
#include <vector>

#include "tools/eval/tracking_stats.hpp"
#include "tools/replay/run_log.hpp"

namespace orchard::replay {

struct LoopTiming {
  bool ok = false;
  std::size_t status_messages = 0;
  /// Rate, cycles and overruns of the last report; p50 the median of the reported p50s,
  /// p99 and max the largest reported (jitter and compute alike).
  firmware::LoopStatsSummary loop;
  std::size_t commands = 0;          ///< DRIVE_CMD messages
  double command_period_p50_ms = 0.0;  ///< DRIVE_CMD inter-arrival at the logger
  double command_period_p99_ms = 0.0;
  double command_period_max_ms = 0.0;
  int64_t cycle_gaps = 0;            ///< DRIVE_CMD cycles missing from the log
  std::string final_state;           ///< last reported state name and fault text
};

/// Where the scored trajectory comes from.
enum class TrajectorySource { kSimTruth, kRobotPose, kTracking, kNone };
const char* to_string(TrajectorySource source);

struct RunScore {
  eval::TrackingStats stats;
  TrajectorySource source = TrajectorySource::kNone;
  LoopTiming timing;
};

/// The trajectory to score: SIM_TRUTH when present (the true robot), else ROBOT_POSE, else
/// the poses the controller used in TRACKING.
std::vector<eval::TrajectorySample> trajectory_of(const RunLog& run, TrajectorySource& source);

LoopTiming loop_timing(const RunLog& run);

/// Scores the run against its tracked path (stats.ok false with a message if it cannot).
RunScore score_run(const RunLog& run, const eval::TrackingStatsConfig& config = {});

/// Name of a controller_status_t STATE_* value: the controller's own (firmware::to_string of
/// the state) in capitals, "IDLE" .. "STOPPING"; "UNKNOWN" for a value it does not have.
std::string controller_state_name(int state);

}  // namespace orchard::replay
