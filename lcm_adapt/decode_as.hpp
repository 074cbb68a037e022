#pragma once
/// decode_as<Msg>(buf, len, limits): lcm_adapt's validated decode chosen by message type, for
/// readers generic over the message (the replay's log decoder, the Foxglove converter).

#include <cstddef>

#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/grid_chunks.hpp"

namespace orchard::lcm_adapt {

namespace detail {
// The decode_* of decode.hpp by message type.
inline auto decoder_of(const orchard::path_t*) { return &decode_path_msg; }
inline auto decoder_of(const orchard::path_chunk_t*) { return &decode_path_chunk; }
inline auto decoder_of(const orchard::path_request_t*) { return &decode_path_request; }
inline auto decoder_of(const orchard::grid_map_t*) { return &decode_grid_map_msg; }
inline auto decoder_of(const orchard::grid_chunk_t*) { return &decode_grid_chunk; }
inline auto decoder_of(const orchard::point_cloud_t*) { return &decode_point_cloud; }
inline auto decoder_of(const orchard::control_request_t*) { return &decode_control_request; }
inline auto decoder_of(const orchard::plan_request_t*) { return &decode_plan_request; }
inline auto decoder_of(const orchard::gnss_fix_t*) { return &decode_gnss_fix; }
inline auto decoder_of(const orchard::robot_pose_t*) { return &decode_robot_pose; }
inline auto decoder_of(const orchard::tracking_t*) { return &decode_tracking; }
inline auto decoder_of(const orchard::controller_status_t*) { return &decode_controller_status; }
inline auto decoder_of(const orchard::planner_status_t*) { return &decode_planner_status; }
inline auto decoder_of(const orchard::mapper_status_t*) { return &decode_mapper_status; }
inline auto decoder_of(const orchard::drive_cmd_t*) { return &decode_drive_cmd; }
inline auto decoder_of(const orchard::chassis_state_t*) { return &decode_chassis_state; }
inline auto decoder_of(const orchard::sim_clock_t*) { return &decode_sim_clock; }
inline auto decoder_of(const orchard::sim_clock_ack_t*) { return &decode_sim_clock_ack; }
}  // namespace detail

/// The validated decode of message type `Msg` (decode.hpp's decode_*, chosen by type): for
/// readers generic over the message, such as log decoders and bridges.
template <class Msg>
Decoded<Msg> decode_as(const void* buf, std::size_t len, const Limits& limits) {
  return detail::decoder_of(static_cast<const Msg*>(nullptr))(buf, len, limits);
}

}  // namespace orchard::lcm_adapt
