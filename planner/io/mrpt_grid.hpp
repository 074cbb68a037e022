#pragma once
/// Conversions between common::OccupancyGrid and MRPT's COccupancyGridMap2D (whose cells hold
/// the probability of being free: 1 free, 0 occupied, 0.5 unknown), and MRPT .gridmap files.

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <string>

#include "common/grid_map.hpp"

namespace orchard::planner::io {

/// Same resolution and extent (MRPT snaps the origin to a multiple of the resolution);
/// unknown -> 0.5, occupancy o -> 1 - o/100.
mrpt::maps::COccupancyGridMap2D to_mrpt(const common::OccupancyGrid& grid);
/// Free probability p -> occupancy round(100 (1 - p)); exactly 0.5 -> unknown.
common::OccupancyGrid from_mrpt(const mrpt::maps::COccupancyGridMap2D& map);

/// Reads a serialized COccupancyGridMap2D (.gridmap, gzip or plain); throws std::runtime_error.
common::OccupancyGrid read_mrpt_gridmap(const std::string& path);
/// Writes a gzip-compressed serialized COccupancyGridMap2D (atomically).
void write_mrpt_gridmap(const std::string& path, const common::OccupancyGrid& grid);

}  // namespace orchard::planner::io
