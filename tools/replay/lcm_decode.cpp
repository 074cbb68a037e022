#include "tools/replay/lcm_decode.hpp"

#include <orchard/chassis_state_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/drive_cmd_t.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/path_chunk_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/tracking_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <cstdlib>
#include <functional>
#include <sstream>
#include <map>
#include <memory>
#include <unordered_map>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/decode_as.hpp"
#include "lcm_adapt/path_chunks.hpp"

namespace orchard::replay {
namespace {

common::SegmentKind to_kind(int8_t k) {
  if (k == 1) return common::SegmentKind::kHeadlandTurn;
  if (k == 2) return common::SegmentKind::kTransit;
  return common::SegmentKind::kRow;
}

eval::TrajectorySample to_pose(double t, const orchard::robot_pose_t& m) {
  return {t, m.x_m, m.y_m, m.yaw_rad, m.v_mps, m.omega_radps};
}

GnssSample to_gnss(double t, const orchard::gnss_fix_t& m) {
  GnssSample g{t, {m.east_m, m.north_m}, m.fix_quality, {}, {}, {}};
  if (m.gst_valid != 0) g.std_m = Eigen::Vector2d(m.std_east_m, m.std_north_m);
  if (m.heading_valid != 0) g.yaw_enu_rad = m.yaw_enu_rad;
  if (m.velocity_valid != 0) g.speed_mps = m.speed_mps;
  return g;
}

TrackingSample to_tracking(double t, const orchard::tracking_t& m) {
  return {t,
          m.cycle,
          m.path_id,
          to_kind(m.segment_kind),
          {m.x_m, m.y_m, m.yaw_rad},
          m.s_m,
          m.lateral_error_m,
          m.heading_error_rad,
          m.lookahead_m,
          m.curvature_cmd_radpm,
          m.integral_m_s,
          m.v_cmd_mps,
          m.omega_cmd_radps};
}

StatusSample to_status(double t, const orchard::controller_status_t& m) {
  StatusSample s;
  s.t_s = t;
  s.state = m.state;
  s.fault_text = m.fault_text;
  s.loop = lcm_adapt::loop_stats_of(m);
  return s;
}

/// Stores one event in the run; "" when it did, else why not (the decoder's reason).
using Handler = std::function<std::string(const EventView&, RunLog&)>;

/// Seconds since the log's start: the sender's own stamp (taken where the data arose, e.g.
/// the control cycle) when it agrees with the logger's receive time within a second (same
/// wall clock), else the receive time (a sender on a simulated or unset clock).
double stamp_s(int64_t utime, const EventView& ev, int64_t t0_us) {
  const bool usable = utime > 0 && std::llabs(utime - ev.timestamp_us) < 1'000'000;
  return static_cast<double>((usable ? utime : ev.timestamp_us) - t0_us) * 1e-6;
}

/// Decodes through lcm_adapt (wire walk against the packet size, then lcm-gen, then the type's
/// checks) and stores the message at its time stamp.
template <class Msg, class F>
Handler make_handler(F store) {
  return [store](const EventView& ev, RunLog& run) -> std::string {
    const auto d = lcm_adapt::decode_as<Msg>(ev.data.data(), ev.data.size(), {});
    if (!d) return d.error;
    store(stamp_s(d.value->utime, ev, run.t0_us), *d.value, run);
    return {};
  };
}

/// SIM_TRUTH and ROBOT_POSE: the same message type into two series of the run.
Handler pose_handler(std::vector<eval::TrajectorySample> RunLog::*series) {
  return make_handler<orchard::robot_pose_t>(
      [series](double t, const orchard::robot_pose_t& m, RunLog& r) {
        (r.*series).push_back(to_pose(t, m));
      });
}

std::unordered_map<std::string_view, Handler> handlers() {
  namespace ch = orchard::channels;
  std::unordered_map<std::string_view, Handler> h;
  h[ch::kPath] = [](const EventView& ev, RunLog& r) -> std::string {
    const auto msg = lcm_adapt::decode_path_msg(ev.data.data(), ev.data.size(), {});
    if (!msg) return msg.error;
    auto path = lcm_adapt::to_core(*msg.value, {});
    if (!path) return path.error;
    r.paths[msg.value->path_id] = std::move(*path.value);
    return {};
  };
  // Chunks of each path id are assembled as they come; the path is stored once complete.
  auto assembling = std::make_shared<std::map<int64_t, lcm_adapt::PathAssembler>>();
  h[ch::kPathChunk] = [assembling](const EventView& ev, RunLog& r) -> std::string {
    const auto c = lcm_adapt::decode_path_chunk(ev.data.data(), ev.data.size(), {});
    if (!c) return c.error;
    auto it = assembling->try_emplace(c.value->path_id, lcm_adapt::AssemblerConfig{}).first;
    const auto res = it->second.add(*c.value, 0);
    using O = lcm_adapt::PathAssembler::Outcome;
    if (res.outcome == O::kCompleted) r.paths[c.value->path_id] = *it->second.take();
    if (res.outcome == O::kInvalid || res.outcome == O::kCorrupt) {
      return "path " + std::to_string(c.value->path_id) + " chunk " +
             std::to_string(c.value->chunk_index) + ": " + res.error;
    }
    return {};
  };
  h[ch::kDriveCmd] = make_handler<orchard::drive_cmd_t>(
      [](double t, const orchard::drive_cmd_t& m, RunLog& r) {
        r.drive.push_back({t, m.cycle, m.v_mps, m.omega_radps, m.enabled != 0, m.reason});
      });
  h[ch::kSimTruth] = pose_handler(&RunLog::truth);
  h[ch::kRobotPose] = pose_handler(&RunLog::robot_pose);
  h[ch::kGnssFix] = make_handler<orchard::gnss_fix_t>(
      [](double t, const orchard::gnss_fix_t& m, RunLog& r) { r.gnss.push_back(to_gnss(t, m)); });
  h[ch::kChassisState] = make_handler<orchard::chassis_state_t>(
      [](double t, const orchard::chassis_state_t& m, RunLog& r) {
        // The controller republishes on every feedback frame (0x211, 0x221, 0x311): keep a
        // motion value at the time it first arrived, not again at later frames' times.
        if (!r.chassis.empty() && r.chassis.back().v_mps == m.v_mps &&
            r.chassis.back().omega_radps == m.omega_radps) {
          return;
        }
        r.chassis.push_back({t, m.v_mps, m.omega_radps, m.odom_left_m, m.odom_right_m});
      });
  h[ch::kTracking] = make_handler<orchard::tracking_t>(
      [](double t, const orchard::tracking_t& m, RunLog& r) {
        r.tracking.push_back(to_tracking(t, m));
      });
  h[ch::kControllerStatus] = make_handler<orchard::controller_status_t>(
      [](double t, const orchard::controller_status_t& m, RunLog& r) {
        r.status.push_back(to_status(t, m));
      });
  return h;
}

bool has_channel(const RunLog& run, const std::string& name) {
  const auto it = run.events_per_channel.find(name);
  return it != run.events_per_channel.end() && it->second > 0;
}

}  // namespace

std::vector<std::string> required_channels(Task task) {
  namespace ch = orchard::channels;
  const std::string measured = std::string(ch::kSimTruth) + "|" + ch::kGnssFix;
  const std::string path = std::string(ch::kPathChunk) + "|" + ch::kPath;
  switch (task) {
    case Task::kScore:
      return {path, std::string(ch::kSimTruth) + "|" + ch::kTracking, ch::kControllerStatus};
    case Task::kIdentify:
      return {ch::kDriveCmd, std::string(ch::kSimTruth) + "|" + ch::kGnssFix + "|" +
                                 ch::kChassisState};
    case Task::kTune:
      return {path, ch::kDriveCmd, measured, ch::kChassisState};
  }
  return {};
}

std::vector<std::string> missing_channels(const RunLog& run, Task task) {
  std::vector<std::string> missing;
  for (const std::string& need : required_channels(task)) {
    bool any = false;
    std::stringstream alternatives(need);
    for (std::string name; std::getline(alternatives, name, '|');) {
      any = any || has_channel(run, name);
    }
    if (!any) missing.push_back(need);
  }
  return missing;
}

RunLog decode_run(const EventLog& log) {
  const auto table = handlers();
  RunLog run;
  if (!log.events.empty()) run.t0_us = log.events.front().timestamp_us;
  for (const EventView& ev : log.events) {
    const auto it = table.find(ev.channel);
    if (it == table.end()) {
      ++run.events_per_channel[std::string(ev.channel)];
      continue;
    }
    const std::string why = it->second(ev, run);
    if (why.empty()) {
      ++run.events_per_channel[std::string(ev.channel)];
    } else {
      run.decode_errors.push_back("at byte " + std::to_string(ev.offset_bytes) + ": " +
                                  std::string(ev.channel) + ": " + why + " (" +
                                  std::to_string(ev.data.size()) + " bytes)");
    }
  }
  return run;
}

}  // namespace orchard::replay
