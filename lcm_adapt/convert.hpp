#pragma once
/// The one converter per message between LCM types and core values (path_t, grid_map_t),
/// plus the raw-bytes front doors decode_path / decode_grid_map that subscribers call.

#include <orchard/controller_status_t.hpp>
#include <orchard/grid_map_t.hpp>
#include <orchard/path_t.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/grid_map.hpp"
#include "common/path.hpp"
#include "firmware_host/rt/loop_stats.hpp"
#include "lcm_adapt/decode.hpp"

namespace orchard::lcm_adapt {

/// Checks shared by path_t and assembled chunks: at most limits.max_path_samples, every number
/// finite, segment kinds known, arc length non-decreasing. (Speed and step limits are the
/// controller's policy: common::validate_path.) Returns the reason or nullopt.
std::optional<std::string> check_samples(const std::vector<common::PathSample>& samples,
                                         const Limits& limits);
/// The frame a path or grid may name: "map" (empty is read as "map" for older senders).
std::optional<std::string> check_frame(const std::string& frame);

/// A datum as datum_t (nullopt: all zero, "not stated") and back.
orchard::datum_t to_message(const std::optional<common::Datum>& datum);
std::optional<common::Datum> to_core(const orchard::datum_t& msg);
/// Why a stated datum is not `own` (origins further apart than tolerance_m, or not a valid
/// datum), naming both and the distance; nullopt when it is the same or not stated.
std::optional<std::string> check_datum(const orchard::datum_t& stated, const common::Datum& own,
                                       double tolerance_m);
/// The warning for a datum not stated (older senders and logs), or nullopt when stated.
std::optional<std::string> unstated_datum_warning(const orchard::datum_t& stated,
                                                  const std::string& what);

/// The sample columns path_t and path_chunk_t share (x_m, y_m, yaw_rad, curvature_radpm,
/// speed_mps, s_m, segment_kind: one array per PathSample member), in one place for both.
/// Their sizes, in that order.
template <class Msg>
std::array<std::size_t, 7> sample_column_sizes(const Msg& m) {
  return {m.x_m.size(),       m.y_m.size(), m.yaw_rad.size(),     m.curvature_radpm.size(),
          m.speed_mps.size(), m.s_m.size(), m.segment_kind.size()};
}
/// Sample i of the columns (the caller checked the sizes).
template <class Msg>
common::PathSample sample_at(const Msg& m, std::size_t i) {
  return {m.x_m[i], m.y_m[i], m.yaw_rad[i], m.curvature_radpm[i], m.speed_mps[i], m.s_m[i],
          static_cast<common::SegmentKind>(m.segment_kind[i])};
}
/// The columns and num_samples := `samples`.
template <class Msg>
void set_samples(Msg& m, std::span<const common::PathSample> samples) {
  const std::size_t n = samples.size();
  m.num_samples = static_cast<int32_t>(n);
  m.x_m.resize(n);
  m.y_m.resize(n);
  m.yaw_rad.resize(n);
  m.curvature_radpm.resize(n);
  m.speed_mps.resize(n);
  m.s_m.resize(n);
  m.segment_kind.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const common::PathSample& s = samples[i];
    m.x_m[i] = s.x_m;
    m.y_m[i] = s.y_m;
    m.yaw_rad[i] = s.yaw_rad;
    m.curvature_radpm[i] = s.curvature_radpm;
    m.speed_mps[i] = s.speed_mps;
    m.s_m[i] = s.s_m;
    m.segment_kind[i] = static_cast<int8_t>(s.kind);
  }
}

/// path_t to a core Path (arrays equal num_samples, frame, datum against limits.own_datum,
/// check_samples).
Decoded<common::Path> to_core(const orchard::path_t& msg, const Limits& limits);
/// A core Path as path_t (frame "map", the given datum; nullopt is sent as not stated).
orchard::path_t to_message(const common::Path& path, int64_t path_id, int64_t utime_us,
                           const std::optional<common::Datum>& datum = std::nullopt);
/// PATH bytes to a core Path: decode_path_msg, then to_core.
Decoded<common::Path> decode_path(const void* buf, std::size_t len, const Limits& limits);

/// grid_map_t to an OccupancyGrid (sizes agree, frame, common::validate_grid); the datum is
/// carried into the grid (the receiver decides what a foreign one means).
Decoded<common::OccupancyGrid> to_core(const orchard::grid_map_t& msg, const Limits& limits);
/// An OccupancyGrid as grid_map_t (frame "map", the grid's datum).
orchard::grid_map_t to_message(const common::OccupancyGrid& grid, int64_t utime_us);
/// GRID_MAP bytes to an OccupancyGrid.
Decoded<common::OccupancyGrid> decode_grid_map(const void* buf, std::size_t len,
                                               const Limits& limits);

/// The controller loop's timing summary as CONTROLLER_STATUS carries it (cycles, overruns, rate,
/// jitter and compute p50/p99/max), both ways: the controller writes it, replay and mission read.
void set_loop_stats(orchard::controller_status_t& msg, const firmware::LoopStatsSummary& stats);
firmware::LoopStatsSummary loop_stats_of(const orchard::controller_status_t& msg);

}  // namespace orchard::lcm_adapt
