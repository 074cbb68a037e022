#include "tools/eval/lcm_run_log.hpp"

#include <algorithm>

#include <orchard/robot_pose_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <map>

#include <stdexcept>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "lcm_log/event_log.hpp"

namespace orchard::eval {
namespace {

/// A path arrived (whole on PATH, or its last chunk on PATH_CHUNK) at log time `stamp`.
void take_path(common::Path path, int64_t id, int64_t stamp, const RunLogOptions& opt,
               int64_t& path_time, RunLog& out) {
  ++out.paths_seen;
  if (opt.path_id != 0 && id != opt.path_id) return;
  // The planner re-publishes its latest path periodically: the run starts when a path id first
  // arrives, not at its latest repetition.
  if (path_time == 0 || id != out.path_id) path_time = stamp;
  out.path = std::move(path);
  out.path_id = id;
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
  const lcm_adapt::Limits limits;
  std::map<int64_t, lcm_adapt::PathAssembler> assembling;  // by path id
  std::map<int64_t, int64_t> first_chunk;                  // log time of a path's first chunk
  while (const std::optional<lcm_log::EventView> ev = log.next()) {
    ++out.events;
    if (ev->channel == opt.path_channel) {
      const auto msg = lcm_adapt::decode_path_msg(ev->data.data(), ev->data.size(), limits);
      auto p = msg ? lcm_adapt::to_core(*msg.value, limits) : lcm_adapt::Decoded<common::Path>{};
      if (!p) {
        ++out.decode_errors;
        continue;
      }
      take_path(std::move(*p.value), msg.value->path_id, ev->timestamp_us, opt, path_time, out);
    } else if (ev->channel == channels::kPathChunk) {
      const auto c = lcm_adapt::decode_path_chunk(ev->data.data(), ev->data.size(), limits);
      if (!c) {
        ++out.decode_errors;
        continue;
      }
      auto [it, fresh] = assembling.try_emplace(c.value->path_id, lcm_adapt::AssemblerConfig{limits});
      if (fresh) first_chunk[c.value->path_id] = ev->timestamp_us;
      const auto r = it->second.add(*c.value, 0);
      if (r.outcome == lcm_adapt::PathAssembler::Outcome::kCompleted) {
        take_path(*it->second.take(), c.value->path_id, first_chunk[c.value->path_id], opt,
                  path_time, out);
      } else if (r.outcome == lcm_adapt::PathAssembler::Outcome::kInvalid ||
                 r.outcome == lcm_adapt::PathAssembler::Outcome::kCorrupt) {
        ++out.decode_errors;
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
  // In message time (utime: the simulated clock in a --fast run), not in the order the recorder
  // wrote them: lcm-logger stamps arrival on the wall clock and cannot follow SIM_CLOCK.
  std::stable_sort(truth.begin(), truth.end(),
                   [](const auto& a, const auto& b) { return a.second.t_s < b.second.t_s; });
  for (auto& [stamp, sample] : truth) {
    if (opt.truth_after_path && path_time != 0 && stamp < path_time) continue;
    if (out.truth.empty()) out.first_utime = static_cast<int64_t>(sample.t_s);
    sample.t_s = (sample.t_s - static_cast<double>(out.first_utime)) * 1e-6;
    out.truth.push_back(sample);
  }
  return out;
}

}  // namespace orchard::eval
