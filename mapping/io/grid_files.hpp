#pragma once
/// The grid's files: ROS map_server PGM + YAML (common/map_server_io) and the MRPT gridmap.
/// The grid builder (mapping/grid) computes; this adapter writes.

#include <optional>
#include <string>

#include "common/geodesy.hpp"

#include "mapping/grid/navigation_grid.hpp"

namespace orchard::mapping::io {

struct GridFiles {
  std::string yaml;     ///< map_server YAML
  std::string pgm;      ///< its image
  std::string gridmap;  ///< MRPT serialised COccupancyGridMap2D (gzip)
};

/// Writes `<dir>/<stem>.yaml`, `<dir>/<stem>.pgm` and `<dir>/<stem>.gridmap`, each through a
/// temporary file. Throws std::runtime_error (common::MapIoError) naming the file.
/// The YAML names `datum` (nullopt: not stated).
GridFiles write_grid_files(const grid::NavigationGridBuilder& builder, const std::string& dir,
                           const std::string& stem = "grid",
                           const std::optional<common::Datum>& datum = std::nullopt);

}  // namespace orchard::mapping::io
