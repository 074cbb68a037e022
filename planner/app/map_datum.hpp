#pragma once
/// A map from another datum: the planner's policy (planner.yaml `map_datum`). A grid whose datum
/// lies within tolerance of the site datum is used as it is; a grid with no datum (older files
/// and logs) is taken to be in the site datum, with a warning; a foreign one is refused, or
/// converted by shifting its origin to where it lies in the site frame (GeographicLib
/// LocalCartesian), as long as the rotation between the two ENU frames, which a grid cannot
/// carry, moves no cell by more than a quarter of a cell (about the origin corner, which is
/// converted exactly).

#include <optional>
#include <string>

#include "common/geodesy.hpp"
#include "common/grid_map.hpp"

namespace orchard::planner::app {

struct MapDatumConfig {
  bool convert = true;        ///< false: refuse a foreign datum
  double tolerance_m = 0.05;  ///< origins closer than this are the same datum [m]
};

struct MapDatumResult {
  std::optional<common::OccupancyGrid> grid;  ///< in the site datum; nullopt: refused
  bool converted = false;
  double shift_x_m = 0.0, shift_y_m = 0.0;  ///< origin change when converted [m]
  double yaw_ignored_rad = 0.0;             ///< rotation left out when converted [rad]
  std::string message;  ///< what was done (or why refused); empty when the datum was ours
  bool warning = false; ///< message is a warning (not stated, converted)
};

/// `source` names the map in messages (a file or "GRID_MAP").
MapDatumResult reconcile_map_datum(common::OccupancyGrid grid, const common::Datum& site,
                                   const MapDatumConfig& config, const std::string& source);

}  // namespace orchard::planner::app
