#pragma once
/// Validated decoding of every orchard LCM message from raw bytes. Each decode_* walks the wire
/// format first (WireCursor: string lengths and array counts against the packet size and the
/// configured Limits), then runs lcm-gen's decode inside a try block, then checks what the
/// type promises (finite numbers, known enums). Nothing here throws for bad input: the result
/// carries the value or the reason.

#include <orchard/chassis_state_t.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/drive_cmd_t.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/grid_map_t.hpp>
#include <orchard/mapper_status_t.hpp>
#include <orchard/path_chunk_t.hpp>
#include <orchard/path_request_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard/plan_request_t.hpp>
#include <orchard/planner_status_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard/sim_clock_ack_t.hpp>
#include <orchard/sim_clock_t.hpp>
#include <orchard/tracking_t.hpp>

#include <climits>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "common/geodesy.hpp"
#include "lcm_adapt/wire.hpp"

namespace orchard::lcm_adapt {

/// Sizes a received message may claim. Checked before anything is allocated.
struct Limits {
  std::size_t max_path_samples = 1'000'000;   ///< whole path (path_t, or all chunks together)
  std::size_t max_chunk_samples = 4'096;      ///< one path_chunk_t
  std::size_t max_chunk_cells = 60'000;       ///< one grid_chunk_t (under a 64 KB datagram)
  std::size_t max_missing_chunks = 8'192;     ///< one path_request_t
  std::size_t max_grid_cells = 16'777'216;    ///< grid_map_t (4096 x 4096)
  std::size_t max_cloud_points = 1'048'576;   ///< point_cloud_t (OS1-128 x 2048 is 262144)
  std::size_t max_string_bytes = 4'096;       ///< any string field
  std::size_t max_status_channels = 64;       ///< per-channel counters in a status message
  /// The receiver's own datum: a path (path_t or chunks) whose stated datum lies further than
  /// datum_tolerance_m from it is refused; a datum not stated (all zero) is accepted.
  /// nullopt: no datum check (tools that only display).
  std::optional<common::Datum> own_datum;
  double datum_tolerance_m = 0.05;            ///< [m] distance between the two origins
};

/// A value, or why there is none.
template <class T>
struct Decoded {
  std::optional<T> value;
  std::string error;  ///< names the type, the field and the byte offset; empty when ok

  bool ok() const { return value.has_value(); }
  explicit operator bool() const { return ok(); }
  static Decoded failure(std::string why) { return Decoded{std::nullopt, std::move(why)}; }
  static Decoded success(T v) { return Decoded{std::move(v), {}}; }
};

namespace detail {

/// Fingerprint, then `check` (the type's variable-length fields), then lcm-gen decode.
template <class Msg, class Check>
Decoded<Msg> decode_with(const void* buf, std::size_t len, const Limits& limits, Check check) {
  const std::string type = Msg::getTypeName();
  if (len > static_cast<std::size_t>(INT_MAX)) {
    return Decoded<Msg>::failure(type + ": packet of " + std::to_string(len) + " bytes");
  }
  WireCursor c(buf, len, Msg::getTypeName());
  if (!c.fingerprint(Msg::getHash()) || !check(c, limits)) return Decoded<Msg>::failure(c.error());
  Msg m{};
  try {
    if (m.decode(buf, 0, static_cast<int>(len)) < 0) {
      return Decoded<Msg>::failure(type + ": truncated or malformed (" + std::to_string(len) +
                                   " bytes)");
    }
  } catch (const std::exception& e) {  // lcm-gen throws length_error/bad_alloc on hostile sizes
    return Decoded<Msg>::failure(type + ": decode failed: " + e.what());
  }
  return Decoded<Msg>::success(std::move(m));
}

/// For types with no variable-length field before the end.
inline bool no_check(WireCursor&, const Limits&) { return true; }

}  // namespace detail

Decoded<orchard::path_t> decode_path_msg(const void* buf, std::size_t len, const Limits& limits);
Decoded<orchard::path_chunk_t> decode_path_chunk(const void* buf, std::size_t len,
                                                 const Limits& limits);
Decoded<orchard::path_request_t> decode_path_request(const void* buf, std::size_t len,
                                                     const Limits& limits);
Decoded<orchard::grid_map_t> decode_grid_map_msg(const void* buf, std::size_t len,
                                                 const Limits& limits);
Decoded<orchard::point_cloud_t> decode_point_cloud(const void* buf, std::size_t len,
                                                   const Limits& limits);
/// Also refuses commands outside CMD_START .. CMD_HEARTBEAT.
Decoded<orchard::control_request_t> decode_control_request(const void* buf, std::size_t len,
                                                           const Limits& limits);
/// Also refuses non-finite poses and speed, and unknown modes.
Decoded<orchard::plan_request_t> decode_plan_request(const void* buf, std::size_t len,
                                                     const Limits& limits);
/// Also refuses non-finite map-frame position or yaw.
Decoded<orchard::gnss_fix_t> decode_gnss_fix(const void* buf, std::size_t len, const Limits& limits);
Decoded<orchard::robot_pose_t> decode_robot_pose(const void* buf, std::size_t len,
                                                 const Limits& limits);
Decoded<orchard::tracking_t> decode_tracking(const void* buf, std::size_t len, const Limits& limits);
Decoded<orchard::controller_status_t> decode_controller_status(const void* buf, std::size_t len,
                                                               const Limits& limits);
Decoded<orchard::planner_status_t> decode_planner_status(const void* buf, std::size_t len,
                                                         const Limits& limits);
Decoded<orchard::mapper_status_t> decode_mapper_status(const void* buf, std::size_t len,
                                                       const Limits& limits);
Decoded<orchard::drive_cmd_t> decode_drive_cmd(const void* buf, std::size_t len,
                                               const Limits& limits);
Decoded<orchard::chassis_state_t> decode_chassis_state(const void* buf, std::size_t len,
                                                       const Limits& limits);
Decoded<orchard::sim_clock_t> decode_sim_clock(const void* buf, std::size_t len,
                                               const Limits& limits);
Decoded<orchard::sim_clock_ack_t> decode_sim_clock_ack(const void* buf, std::size_t len,
                                                       const Limits& limits);

}  // namespace orchard::lcm_adapt
