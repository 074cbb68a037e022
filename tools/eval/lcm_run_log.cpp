#include "tools/eval/lcm_run_log.hpp"

#include <orchard/path_t.hpp>
#include <orchard/robot_pose_t.hpp>

#include <stdexcept>

#include "lcm_log/event_log.hpp"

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

/// lcm-gen's decode returns < 0 on a short buffer but throws (length_error, bad_alloc) on a
/// hostile array size: both are a message that does not decode.
template <class Msg>
bool decode(const lcm_log::EventView& ev, Msg& m) {
  try {
    return m.decode(ev.data.data(), 0, static_cast<int>(ev.data.size())) >= 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

RunLog read_run_log(const std::string& file, const RunLogOptions& opt) {
  lcm_log::EventLogReader log(file);
  RunLog out;
  int64_t path_time = 0;
  std::vector<std::pair<int64_t, TrajectorySample>> truth;
  while (const std::optional<lcm_log::EventView> ev = log.next()) {
    ++out.events;
    if (ev->channel == opt.path_channel) {
      orchard::path_t m{};
      if (!decode(*ev, m) || m.num_samples < 0) {
        ++out.decode_errors;
        continue;
      }
      ++out.paths_seen;
      if (opt.path_id == 0 || m.path_id == opt.path_id) {
        // The planner re-publishes its latest PATH periodically: the run starts when a path
        // id first arrives, not at its latest repetition.
        if (path_time == 0 || m.path_id != out.path_id) path_time = ev->timestamp_us;
        out.path = to_path(m);
        out.path_id = m.path_id;
      }
    } else if (ev->channel == opt.truth_channel) {
      orchard::robot_pose_t m{};
      if (!decode(*ev, m)) {
        ++out.decode_errors;
        continue;
      }
      truth.push_back({ev->timestamp_us, {static_cast<double>(m.utime), m.x_m, m.y_m, m.yaw_rad, m.v_mps}});
    }
  }
  for (const lcm_log::LogError& e : log.errors()) out.log_errors.push_back(file + ": " + e.message);
  out.truncated = log.truncated();
  out.bytes_skipped = log.bytes_skipped();
  for (auto& [stamp, sample] : truth) {
    if (opt.truth_after_path && path_time != 0 && stamp < path_time) continue;
    if (out.truth.empty()) out.first_utime = static_cast<int64_t>(sample.t_s);
    sample.t_s = (sample.t_s - static_cast<double>(out.first_utime)) * 1e-6;
    out.truth.push_back(sample);
  }
  return out;
}

}  // namespace orchard::eval
