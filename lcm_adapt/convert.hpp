#pragma once
/// The one converter per message between LCM types and core values (path_t, grid_map_t),
/// plus the raw-bytes front doors decode_path / decode_grid_map that subscribers call.

#include <orchard/grid_map_t.hpp>
#include <orchard/path_t.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/grid_map.hpp"
#include "common/path.hpp"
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

}  // namespace orchard::lcm_adapt
