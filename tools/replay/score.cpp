#include "tools/replay/score.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "firmware_host/core/controller.hpp"

namespace orchard::replay {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

const char* to_string(TrajectorySource s) {
  switch (s) {
    case TrajectorySource::kSimTruth: return "SIM_TRUTH";
    case TrajectorySource::kRobotPose: return "ROBOT_POSE";
    case TrajectorySource::kTracking: return "TRACKING";
    case TrajectorySource::kNone: return "none";
  }
  return "none";
}

std::string controller_state_name(int state) {
  using firmware::ControllerState;
  if (state < static_cast<int>(ControllerState::kIdle) ||
      state > static_cast<int>(ControllerState::kStopping)) {
    return "UNKNOWN";
  }
  std::string name = firmware::to_string(static_cast<ControllerState>(state));
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return name;
}

std::vector<eval::TrajectorySample> trajectory_of(const RunLog& run, TrajectorySource& source) {
  if (!run.truth.empty()) {
    source = TrajectorySource::kSimTruth;
    return run.truth;
  }
  if (!run.robot_pose.empty()) {
    source = TrajectorySource::kRobotPose;
    return run.robot_pose;
  }
  source = run.tracking.empty() ? TrajectorySource::kNone : TrajectorySource::kTracking;
  std::vector<eval::TrajectorySample> out;
  out.reserve(run.tracking.size());
  for (const TrackingSample& t : run.tracking) {
    const common::Se2& T = t.T_map_base;
    out.push_back({t.t_s, T.x_m, T.y_m, T.yaw_rad, t.v_cmd_mps, t.omega_cmd_radps});
  }
  return out;
}

LoopTiming loop_timing(const RunLog& run) {
  LoopTiming lt;
  lt.status_messages = run.status.size();
  std::vector<double> p50, p50c;
  firmware::LoopStatsSummary& l = lt.loop;
  for (const StatusSample& s : run.status) {
    p50.push_back(s.loop.jitter_p50_us);
    p50c.push_back(s.loop.compute_p50_us);
    l.jitter_p99_us = std::max(l.jitter_p99_us, s.loop.jitter_p99_us);
    l.jitter_max_us = std::max(l.jitter_max_us, s.loop.jitter_max_us);
    l.compute_p99_us = std::max(l.compute_p99_us, s.loop.compute_p99_us);
    l.compute_max_us = std::max(l.compute_max_us, s.loop.compute_max_us);
  }
  l.jitter_p50_us = percentile(p50, 0.5);
  l.compute_p50_us = percentile(p50c, 0.5);
  if (!run.status.empty()) {
    const StatusSample& last = run.status.back();
    l.rate_hz = last.loop.rate_hz;
    l.cycles = last.loop.cycles;
    l.overruns = last.loop.overruns;
    lt.final_state = controller_state_name(last.state);
    if (!last.fault_text.empty()) lt.final_state += " (" + last.fault_text + ")";
  }
  lt.commands = run.drive.size();
  std::vector<double> periods;
  for (std::size_t i = 1; i < run.drive.size(); ++i) {
    periods.push_back(1e3 * (run.drive[i].t_s - run.drive[i - 1].t_s));
    const int64_t step = run.drive[i].cycle - run.drive[i - 1].cycle;
    if (step > 1) lt.cycle_gaps += step - 1;
  }
  lt.command_period_p50_ms = percentile(periods, 0.5);
  lt.command_period_p99_ms = percentile(periods, 0.99);
  lt.command_period_max_ms =
      periods.empty() ? 0.0 : *std::max_element(periods.begin(), periods.end());
  lt.ok = !run.status.empty();
  return lt;
}

RunScore score_run(const RunLog& run, const eval::TrackingStatsConfig& config) {
  RunScore score;
  score.timing = loop_timing(run);
  const common::Path* path = run.tracked_path();
  if (path == nullptr) {
    score.stats.message = "the log has no PATH message";
    return score;
  }
  const std::vector<eval::TrajectorySample> traj = trajectory_of(run, score.source);
  score.stats = eval::evaluate_tracking(*path, traj, config);
  return score;
}

}  // namespace orchard::replay
