#pragma once
/// Path files: GeoJSON (latitude/longitude through the datum, one LineString per segment run)
/// and a PNG of the map with the path coloured by kind, each through a temporary file renamed
/// into place. The path CSV is common/path_csv.hpp (the simulator and evaluator read it too).

#include <string>
#include <vector>

#include "common/geodesy.hpp"
#include "common/grid_map.hpp"
#include "common/path.hpp"
#include "planner/core/field.hpp"

namespace orchard::planner::io {

/// A GeoJSON FeatureCollection: one LineString per segment run with its kind and arc-length
/// range; coordinates [longitude, latitude] (degrees) through the datum.
void write_path_geojson(const std::string& path, const common::Path& p, const common::Datum& datum);

struct RenderOptions {
  int min_size_px = 600;       ///< small maps are scaled up to at least this
  int max_size_px = 2000;      ///< large maps are scaled down to at most this
  std::string title;           ///< drawn in the top-left corner
};

/// Renders the grid (free white, unknown grey, occupied black), the row centrelines and the
/// path coloured by kind (row green, headland turn orange, transit blue).
void write_plan_png(const std::string& path, const common::OccupancyGrid& grid,
                    const common::Path& p, const std::vector<Row>& rows,
                    const RenderOptions& options = {});

}  // namespace orchard::planner::io
