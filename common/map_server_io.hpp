#pragma once
/// ROS map_server grid files: a YAML (image, resolution, origin, negate, occupied_thresh,
/// free_thresh, optional mode) beside a PGM image (P5 binary or P2 ASCII; PNG also read).
/// Image row 0 is the top of the map (largest y), as map_server and map_saver do.
/// Our files add `datum: {latitude_deg, longitude_deg, height_m}` (the map frame's ENU origin;
/// map_server ignores the key); a file without it has its datum "not stated".

#include <optional>
#include <stdexcept>
#include <string>

#include "common/grid_map.hpp"

namespace orchard::common {

/// A map file that cannot be read or written; the message names the file and the key,
/// line or byte at fault.
class MapIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How map_server turns pixel values into occupancy.
enum class MapMode { kTrinary, kScale, kRaw };

struct MapServerMeta {
  std::string image;              ///< image path as written in the YAML
  std::string image_path;         ///< resolved path (relative to the YAML's folder)
  double resolution_m = 0.05;     ///< [m/cell]
  double origin_x_m = 0.0;        ///< map position of the lower-left pixel's corner [m]
  double origin_y_m = 0.0;        ///< [m]
  double origin_yaw_rad = 0.0;    ///< must be 0 (rotated maps are not supported) [rad]
  bool negate = false;            ///< true: white is occupied
  double occupied_thresh = 0.65;  ///< probability above which a cell is occupied
  double free_thresh = 0.196;     ///< probability below which a cell is free
  MapMode mode = MapMode::kTrinary;
  std::optional<Datum> datum;     ///< `datum:` when the file states one
};

/// Reads the YAML only (validated: keys present, thresholds in [0, 1], free < occupied).
MapServerMeta read_map_server_meta(const std::string& yaml_path);

/// Reads a map_server YAML and its image into a grid; throws MapIoError.
OccupancyGrid read_map_server(const std::string& yaml_path);

struct MapWriteOptions {
  double occupied_thresh = 0.65;  ///< written into the YAML
  double free_thresh = 0.196;     ///< written into the YAML
  bool binary = true;             ///< P5 (true) or P2 ASCII
  MapMode mode = MapMode::kTrinary;  ///< kTrinary: 0/205/254 pixels as map_saver writes;
                                     ///< kScale: grey levels keep intermediate occupancy
};

/// Writes `<yaml_path>` and an image beside it (same stem, .pgm), each through a temporary
/// file renamed into place (image first, so a complete YAML always has its image).
/// Throws MapIoError (or std::invalid_argument for an invalid grid).
void write_map_server(const std::string& yaml_path, const OccupancyGrid& grid,
                      const MapWriteOptions& options = {});

}  // namespace orchard::common
