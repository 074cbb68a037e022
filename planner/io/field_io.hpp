#pragma once
/// Field description files: vine row centrelines as polylines, in ENU metres or in
/// latitude/longitude converted through the datum.
///
///   frame: enu                      # or latlon
///   datum: {latitude_deg: 37.07420, longitude_deg: 117.91777, height_m: 0.0}
///   rows:
///     - name: r1
///       points: [{x: 3.0, y: 8.0}, {x: 3.0, y: 136.0}]     # latlon: {lat: .., lon: ..}

#include <string>
#include <vector>

#include "common/geodesy.hpp"
#include "planner/core/field.hpp"

namespace orchard::planner::io {

struct FieldFile {
  std::vector<Row> rows;  ///< in the map frame (ENU) [m]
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
