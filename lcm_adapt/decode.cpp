#include "lcm_adapt/decode.hpp"

#include <cmath>

namespace orchard::lcm_adapt {
namespace {

constexpr std::size_t kPathSampleWireBytes = 6 * 8 + 1;  // six doubles and the segment kind
// Nested LCM structs are encoded in place without a fingerprint: datum_t is three doubles,
// signature_t link_id, timestamp_10us and hmac[32].
constexpr std::size_t kDatumSigWireBytes = 3 * 8 + (1 + 8 + 32);

bool path_samples(WireCursor& c, int32_t n) {
  return c.array(n, 8, "x_m") && c.array(n, 8, "y_m") && c.array(n, 8, "yaw_rad") &&
         c.array(n, 8, "curvature_radpm") && c.array(n, 8, "speed_mps") && c.array(n, 8, "s_m") &&
         c.array(n, 1, "segment_kind");
}

bool check_path(WireCursor& c, const Limits& l) {
  int32_t n = 0;
  return c.fixed(16, "utime/path_id") && c.string("frame", l.max_string_bytes) &&
         c.fixed(kDatumSigWireBytes, "datum/sig") &&
         c.count("num_samples", static_cast<int64_t>(l.max_path_samples), n) && path_samples(c, n);
}

bool check_chunk(WireCursor& c, const Limits& l) {
  int32_t n = 0;
  return c.fixed(16, "utime/path_id") && c.string("frame", l.max_string_bytes) &&
         c.fixed(kDatumSigWireBytes, "datum/sig") && c.fixed(4 * 4 + 8, "chunk header") &&
         c.count("num_samples", static_cast<int64_t>(l.max_chunk_samples), n) && path_samples(c, n);
}

bool check_request(WireCursor& c, const Limits& l) {
  int32_t n = 0;
  return c.fixed(16 + 4, "utime/path_id/chunk_count") &&
         c.count("num_missing", static_cast<int64_t>(l.max_missing_chunks), n) &&
         c.array(n, 4, "missing");
}

bool check_grid(WireCursor& c, const Limits& l) {
  int32_t n = 0;
  return c.fixed(8, "utime") && c.string("frame", l.max_string_bytes) &&
         c.fixed(kDatumSigWireBytes, "datum/sig") && c.fixed(3 * 8 + 2 * 4, "resolution/origin/size") &&
         c.count("num_cells", static_cast<int64_t>(l.max_grid_cells), n) && c.array(n, 1, "cells");
}

bool check_cloud(WireCursor& c, const Limits& l) {
  int32_t n = 0;
  return c.fixed(16, "utime/scan_id") && c.string("sensor", l.max_string_bytes) &&
         c.fixed(8, "rows/cols") &&
         c.count("num_points", static_cast<int64_t>(l.max_cloud_points), n) &&
         c.array(n, 4, "x") && c.array(n, 4, "y") && c.array(n, 4, "z") &&
         c.array(n, 4, "intensity") && c.array(n, 2, "ring") && c.array(n, 4, "time_offset_s");
}

// utime, state, fault_text, then fixed fields up to the path-delivery block (appended).
bool check_controller_status(WireCursor& c, const Limits& l) {
  int32_t n = 0;
  constexpr std::size_t kFixed = 3 * 8 + 7 * 8 + 5 * 8 + 1;  // path_id..can_frames_rx, estop
  constexpr std::size_t kRx = 8 + 4 + 8 + 8 + 1 + 4 + 8 + 8;  // rx_path_id .. rx_resend_requests
  return c.fixed(9, "utime/state") && c.string("fault_text", l.max_string_bytes) &&
         c.fixed(kFixed + kRx, "counters") && c.string("request_refused", l.max_string_bytes) &&
         c.count("num_reject_channels", static_cast<int64_t>(l.max_status_channels), n) &&
         c.strings(n, "reject_channel", l.max_string_bytes) && c.array(n, 8, "reject_count") &&
         c.string("last_reject", l.max_string_bytes) && c.fixed(8 + 1, "commander") &&
         c.string("auth_mode", l.max_string_bytes) && c.fixed(7 * 8, "auth counters") &&
         c.string("auth_last_reject", l.max_string_bytes);
}

bool check_reject_block(WireCursor& c, const Limits& l) {
  int32_t n = 0;
  return c.count("num_reject_channels", static_cast<int64_t>(l.max_status_channels), n) &&
         c.strings(n, "reject_channel", l.max_string_bytes) && c.array(n, 8, "reject_count") &&
         c.string("last_reject", l.max_string_bytes);
}

bool check_planner_status(WireCursor& c, const Limits& l) {
  int32_t skipped = 0;
  return c.fixed(3 * 8 + 1, "utime/request_id/path_id/success") &&
         c.string("message", l.max_string_bytes) && c.fixed(8 + 4 + 8 + 8 + 1 + 4, "figures") &&
         c.count("num_skipped", 100'000, skipped) && c.array(skipped, 4, "skipped_lanes") &&
         c.strings(skipped, "skipped_reasons", l.max_string_bytes) &&
         c.string("turn_summary", l.max_string_bytes) && check_reject_block(c, l);
}

bool check_mapper_status(WireCursor& c, const Limits& l) {
  return c.fixed(3 * 8 + 3 * 4 + 3 * 8 + 1, "counters") &&
         c.string("message", l.max_string_bytes) && check_reject_block(c, l);
}

bool check_sim_clock_ack(WireCursor& c, const Limits& l) {
  return c.fixed(16, "utime/tick") && c.string("client", l.max_string_bytes);
}

template <class Msg>
Decoded<Msg> refuse(const std::string& why) {
  return Decoded<Msg>::failure(std::string(Msg::getTypeName()) + ": " + why);
}

}  // namespace

Decoded<orchard::path_t> decode_path_msg(const void* buf, std::size_t len, const Limits& l) {
  static_assert(kPathSampleWireBytes == 49);
  return detail::decode_with<orchard::path_t>(buf, len, l, check_path);
}

Decoded<orchard::path_chunk_t> decode_path_chunk(const void* buf, std::size_t len, const Limits& l) {
  return detail::decode_with<orchard::path_chunk_t>(buf, len, l, check_chunk);
}

Decoded<orchard::path_request_t> decode_path_request(const void* buf, std::size_t len,
                                                     const Limits& l) {
  return detail::decode_with<orchard::path_request_t>(buf, len, l, check_request);
}

Decoded<orchard::grid_map_t> decode_grid_map_msg(const void* buf, std::size_t len, const Limits& l) {
  return detail::decode_with<orchard::grid_map_t>(buf, len, l, check_grid);
}

Decoded<orchard::point_cloud_t> decode_point_cloud(const void* buf, std::size_t len,
                                                   const Limits& l) {
  return detail::decode_with<orchard::point_cloud_t>(buf, len, l, check_cloud);
}

Decoded<orchard::control_request_t> decode_control_request(const void* buf, std::size_t len,
                                                           const Limits& l) {
  auto d = detail::decode_with<orchard::control_request_t>(buf, len, l, detail::no_check);
  if (d && (d.value->command < orchard::control_request_t::CMD_START ||
            d.value->command > orchard::control_request_t::CMD_HEARTBEAT)) {
    return refuse<orchard::control_request_t>("unknown command " + std::to_string(d.value->command));
  }
  return d;
}

Decoded<orchard::plan_request_t> decode_plan_request(const void* buf, std::size_t len,
                                                     const Limits& l) {
  auto d = detail::decode_with<orchard::plan_request_t>(buf, len, l, detail::no_check);
  if (!d) return d;
  const auto& m = *d.value;
  for (const double v : {m.start_x_m, m.start_y_m, m.start_yaw_rad, m.goal_x_m, m.goal_y_m,
                         m.goal_yaw_rad, m.speed_mps}) {
    if (!std::isfinite(v)) return refuse<orchard::plan_request_t>("a pose or speed is not finite");
  }
  if (m.mode != orchard::plan_request_t::MODE_COVERAGE && m.mode != orchard::plan_request_t::MODE_GOAL) {
    return refuse<orchard::plan_request_t>("unknown mode " + std::to_string(m.mode));
  }
  return d;
}

Decoded<orchard::gnss_fix_t> decode_gnss_fix(const void* buf, std::size_t len, const Limits& l) {
  auto d = detail::decode_with<orchard::gnss_fix_t>(buf, len, l, detail::no_check);
  if (!d) return d;
  const auto& m = *d.value;
  if (!std::isfinite(m.east_m) || !std::isfinite(m.north_m) || !std::isfinite(m.up_m)) {
    return refuse<orchard::gnss_fix_t>("map-frame position is not finite");
  }
  if (m.heading_valid && !std::isfinite(m.yaw_enu_rad)) {
    return refuse<orchard::gnss_fix_t>("heading_valid with a non-finite yaw");
  }
  return d;
}

Decoded<orchard::robot_pose_t> decode_robot_pose(const void* buf, std::size_t len, const Limits& l) {
  return detail::decode_with<orchard::robot_pose_t>(buf, len, l, detail::no_check);
}

Decoded<orchard::tracking_t> decode_tracking(const void* buf, std::size_t len, const Limits& l) {
  return detail::decode_with<orchard::tracking_t>(buf, len, l, detail::no_check);
}

Decoded<orchard::controller_status_t> decode_controller_status(const void* buf, std::size_t len,
                                                               const Limits& l) {
  return detail::decode_with<orchard::controller_status_t>(buf, len, l, check_controller_status);
}

Decoded<orchard::planner_status_t> decode_planner_status(const void* buf, std::size_t len,
                                                         const Limits& l) {
  return detail::decode_with<orchard::planner_status_t>(buf, len, l, check_planner_status);
}

Decoded<orchard::mapper_status_t> decode_mapper_status(const void* buf, std::size_t len,
                                                       const Limits& l) {
  return detail::decode_with<orchard::mapper_status_t>(buf, len, l, check_mapper_status);
}

Decoded<orchard::drive_cmd_t> decode_drive_cmd(const void* buf, std::size_t len, const Limits& l) {
  return detail::decode_with<orchard::drive_cmd_t>(buf, len, l, detail::no_check);
}

Decoded<orchard::chassis_state_t> decode_chassis_state(const void* buf, std::size_t len,
                                                       const Limits& l) {
  return detail::decode_with<orchard::chassis_state_t>(buf, len, l, detail::no_check);
}

Decoded<orchard::sim_clock_t> decode_sim_clock(const void* buf, std::size_t len, const Limits& l) {
  return detail::decode_with<orchard::sim_clock_t>(buf, len, l, detail::no_check);
}

Decoded<orchard::sim_clock_ack_t> decode_sim_clock_ack(const void* buf, std::size_t len,
                                                       const Limits& l) {
  return detail::decode_with<orchard::sim_clock_ack_t>(buf, len, l, check_sim_clock_ack);
}

}  // namespace orchard::lcm_adapt
