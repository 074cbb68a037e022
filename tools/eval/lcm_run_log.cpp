#include "tools/eval/lcm_run_log.hpp"

#include <lcm/lcm-cpp.hpp>
#include <orchard/path_t.hpp>
#include <orchard/robot_pose_t.hpp>

#include <stdexcept>

namespace orchard::eval {
namespace {

common::Path to_path(const orchard::path_t& m) {
  std::vector<common::PathSample> s(static_cast<std::size_t>(m.num_samples));
  for (std::size_t i = 0; i < s.size(); ++i) {
    s[i] = {m.x_m[i], m.y_m[i], m.yaw_rad[i], m.curvature_radpm[i], m.speed_mps[i], m.s_m[i],
            static_cast<common::SegmentKind>(m.segment_kind[i])};
  }
  return common::Path(std::move(s));
}

}  // namespace

RunLog read_run_log(const std::string& file, const RunLogOptions& opt) {
  lcm::LogFile log(file, "r");
  if (!log.good()) throw std::runtime_error(file + ": cannot open the LCM log");
  RunLog out;
  int64_t path_time = 0;
  std::vector<std::pair<int64_t, TrajectorySample>> truth;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    ++out.events;
    if (ev->channel == opt.path_channel) {
      orchard::path_t m{};
      if (m.decode(ev->data, 0, ev->datalen) < 0 || m.num_samples < 0) {
        ++out.decode_errors;
        continue;
      }
      ++out.paths_seen;
      if (opt.path_id == 0 || m.path_id == opt.path_id) {
        // The planner re-publishes its latest PATH periodically: the run starts when a path
        // id first arrives, not at its latest repetition.
        if (path_time == 0 || m.path_id != out.path_id) path_time = ev->timestamp;
        out.path = to_path(m);
        out.path_id = m.path_id;
      }
    } else if (ev->channel == opt.truth_channel) {
      orchard::robot_pose_t m{};
      if (m.decode(ev->data, 0, ev->datalen) < 0) {
        ++out.decode_errors;
        continue;
      }
      truth.push_back({ev->timestamp, {static_cast<double>(m.utime), m.x_m, m.y_m, m.yaw_rad, m.v_mps}});
    }
  }
  for (auto& [stamp, sample] : truth) {
    if (opt.truth_after_path && path_time != 0 && stamp < path_time) continue;
    if (out.truth.empty()) out.first_utime = static_cast<int64_t>(sample.t_s);
    sample.t_s = (sample.t_s - static_cast<double>(out.first_utime)) * 1e-6;
    out.truth.push_back(sample);
  }
  return out;
}

}  // namespace orchard::eval
