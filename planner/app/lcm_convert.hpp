#pragma once
/// Free-function converters between LCM messages and core types.

#include <orchard/grid_map_t.hpp>
#include <orchard/path_t.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "common/grid_map.hpp"
#include "common/path.hpp"

namespace orchard::planner::app {

/// A core Path as path_t (frame "map").
orchard::path_t to_lcm(const common::Path& path, int64_t path_id, int64_t utime);
/// A path_t as a core Path; nullopt with `error` set when the arrays are inconsistent.
std::optional<common::Path> to_core(const orchard::path_t& msg, std::string& error);

/// A grid_map_t as an OccupancyGrid; nullopt with `error` set when it is malformed.
std::optional<common::OccupancyGrid> to_core(const orchard::grid_map_t& msg, std::string& error);
/// An OccupancyGrid as grid_map_t (frame "map").
orchard::grid_map_t to_lcm(const common::OccupancyGrid& grid, int64_t utime);

}  // namespace orchard::planner::app
