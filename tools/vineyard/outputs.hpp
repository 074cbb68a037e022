#pragma once
/// File outputs of the generator (all in the map frame, ENU at the datum):
///  - KITTI-style sequence: velodyne/NNNNNN.bin (float32 x, y, z, intensity per returning
///    point, sensor frame), point_info/NNNNNN.bin (per point: float32 time after the sweep
///    start [s], uint16 ring, uint16 destaggered column, uint8 material, 3 bytes padding),
///    times.txt (sweep start [s]), poses.txt (T_map_sensor at sweep start, 3x4 row-major).
///  - the field YAML of the rows (the planner's input) and trajectory files.

#include <cstdio>
#include <string>
#include <vector>

#include "common/path.hpp"
#include "tools/vineyard/drive.hpp"
#include "tools/vineyard/lidar.hpp"
#include "tools/vineyard/world.hpp"

namespace orchard::vineyard {

class KittiWriter {
 public:
  /// Creates `dir` with velodyne/ and point_info/; throws std::runtime_error on failure.
  explicit KittiWriter(const std::string& dir);
  ~KittiWriter();
  KittiWriter(const KittiWriter&) = delete;
  KittiWriter& operator=(const KittiWriter&) = delete;
  /// Appends one sweep (scan indices must come in order from 0).
  void write(const Scan& scan);
  /// Flushes times.txt and poses.txt.
  void close();

 private:
  std::string dir_;
  std::FILE* times_ = nullptr;
  std::FILE* poses_ = nullptr;
  std::vector<char> buffer_;
};

/// Reads a velodyne .bin back (x, y, z, intensity per point); throws on a bad size.
std::vector<float> read_kitti_bin(const std::string& path);

/// The field description in the planner's format (planner/io/field_io.hpp): frame enu, the
/// datum, rows as centreline polylines `{name: rK, id: K, points: [{x, y}, {x, y}]}` (south
/// end first) in ENU [m]; plus row_spacing_m, headland_m, canopy_width_m and the plot boundary.
void write_field_yaml(const std::string& path, const World& world);

/// The route as CSV (s_m, x_m, y_m, yaw_rad, curvature_radpm, kind).
void write_route_csv(const std::string& path, const common::Path& route);

/// Base trajectory in TUM format (t x y z qx qy qz qw) at `rate_hz`.
void write_trajectory_tum(const std::string& path, const Trajectory& trajectory, double rate_hz);

}  // namespace orchard::vineyard
