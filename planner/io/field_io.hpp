#pragma once
/// Field description files: vine row centrelines as polylines, in ENU metres or in
/// latitude/longitude converted through the datum.
///
///   frame: enu                      # or latlon
///   datum: {latitude_deg: 37.07420, longitude_deg: 117.91777, height_m: 0.0}
///   row_spacing_m: 3.0              # optional description (orchard-vineyard writes these)
///   headland_m: 8.0
///   canopy_width_m: 0.8
///   boundary: [{x: 0, y: 0}, {x: 132, y: 0}, ...]        # optional field outline
///   rows:
///     - name: r1                    # unique
///       id: 1                       # optional, unique
///       points: [{x: 3.0, y: 8.0}, {x: 3.0, y: 136.0}]     # latlon: {lat: .., lon: ..}
///
/// Any other key, a duplicate row name or id, or a non-finite number is an error.

#include <string>
#include <vector>

#include "common/geodesy.hpp"
#include "planner/core/field.hpp"

namespace orchard::planner::io {

struct FieldFile {
  std::vector<Row> rows;  ///< in the map frame (ENU) [m]
  std::vector<Eigen::Vector2d> boundary_m;  ///< field outline (ENU) [m], empty when absent
  double row_spacing_m = 0.0;   ///< as described in the file [m]; 0 when absent
  double headland_m = 0.0;      ///< [m]; 0 when absent
  double canopy_width_m = 0.0;  ///< [m]; 0 when absent
  common::Datum datum;    ///< the file's datum (default: the vineyard's)
  bool latlon = false;    ///< rows were given in latitude/longitude
};

/// Reads and validates a field YAML; throws common::ConfigError naming file, line and key.
FieldFile read_field_yaml(const std::string& path);
/// The same from text (`source_name` stands for the file name in errors).
FieldFile parse_field_yaml(const std::string& text, const std::string& source_name);

/// Writes rows as an ENU field YAML (atomically); throws std::runtime_error.
void write_field_yaml(const std::string& path, const std::vector<Row>& rows,
                      const common::Datum& datum = {});

}  // namespace orchard::planner::io
