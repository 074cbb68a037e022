#include "tools/eval/lcm_run_log.hpp"

#include <algorithm>

#include <orchard/robot_pose_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <map>

#include <stdexcept>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "lcm_adapt/reject_counters.hpp"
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

}  // namespace

RunLog read_run_log(const std::string& file, const RunLogOptions& opt) {
  lcm_log::EventLogReader log(file);
  RunLog out;
  int64_t path_time = 0;
  std::vector<std::pair<int64_t, TrajectorySample>> truth;
  const lcm_adapt::Limits limits;
  std::map<int64_t, lcm_adapt::PathAssembler> assembling;  // by path id
  std::map<int64_t, int64_t> first_chunk;                  // log time of a path's first chunk
  // Every message goes through lcm_adapt's validated decode (sizes against the limits before
  // any allocation, finiteness, monotonic arc length); what fails is counted on its channel.
  lcm_adapt::RejectCounters rejects;
  while (const std::optional<lcm_log::EventView> ev = log.next()) {
    ++out.events;
    const std::string channel(ev->channel);
    if (channel == opt.path_channel) {
      const auto msg = lcm_adapt::decode_path_msg(ev->data.data(), ev->data.size(), limits);
      auto p = msg ? lcm_adapt::to_core(*msg.value, limits)
                   : lcm_adapt::Decoded<common::Path>::failure(msg.error);
      if (!p) {
        rejects.count(channel, p.error);
        continue;
      }
      take_path(std::move(*p.value), msg.value->path_id, ev->timestamp_us, opt, path_time, out);
    } else if (channel == channels::kPathChunk) {
      const auto c = lcm_adapt::decode_path_chunk(ev->data.data(), ev->data.size(), limits);
      if (!c) {
        rejects.count(channel, c.error);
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
        rejects.count(channel, r.error);
      }
    } else if (channel == opt.truth_channel) {
      const auto m = lcm_adapt::decode_robot_pose(ev->data.data(), ev->data.size(), limits);
      if (!m) {
        rejects.count(channel, m.error);
        continue;
      }
      truth.push_back({ev->timestamp_us, {static_cast<double>(m.value->utime), m.value->x_m,
                                          m.value->y_m, m.value->yaw_rad, m.value->v_mps,
                                          m.value->omega_radps}});
    }
  }
  out.decode_errors = rejects.total();
  out.rejects_by_channel = rejects.by_channel();
  out.last_reject = rejects.last();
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
