#pragma once
/// Loads a grid from a file chosen by its extension: a ROS map_server YAML (.yaml/.yml) or an
/// MRPT COccupancyGridMap2D (.gridmap, .gridmap.gz).

#include <string>

#include "common/grid_map.hpp"

namespace orchard::planner::io {

/// Throws std::runtime_error (common::MapIoError for map_server files) naming the file.
common::OccupancyGrid load_grid(const std::string& path);

}  // namespace orchard::planner::io
