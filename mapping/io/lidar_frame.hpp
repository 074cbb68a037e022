#pragma once
/// One LiDAR sweep as every input adapter (KITTI, PCD, Ouster pcap, LCM) hands it to the mapper.

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace orchard::mapping::io {

/// A sweep in the sensor frame. Per-point arrays are either empty or as long as `points_m`.
struct LidarFrame {
  std::int64_t utime_us = 0;           ///< sweep start time [us]
  std::int64_t index = 0;              ///< frame number in its source
  std::string sensor;                  ///< e.g. "os1-64", "hdl-64e"
  int rows = 0;                        ///< beams when organised (ring/col valid), else 0
  int cols = 0;                        ///< columns per sweep when organised, else 0
  std::vector<Eigen::Vector3f> points_m;  ///< sensor frame [m]
  std::vector<float> intensity;        ///< reflectivity / intensity (source units)
  std::vector<std::int16_t> ring;      ///< beam index, 0 = top beam
  std::vector<std::int32_t> col;       ///< destaggered column index
  std::vector<float> time_offset_s;    ///< time of the point after utime_us [s]
  /// Sensor pose in the map frame when the source knows it (simulator truth, KITTI poses).
  std::optional<Eigen::Isometry3d> T_map_sensor;

  std::size_t size() const { return points_m.size(); }
  bool empty() const { return points_m.empty(); }
};

/// What sanitising a scan removed.
struct SanitizeReport {
  std::size_t non_finite = 0;   ///< NaN or infinite coordinates
  std::size_t out_of_range = 0; ///< nearer than min or farther than max range
  std::size_t bad_arrays = 0;   ///< per-point arrays whose length did not match (dropped)
};

/// Drops non-finite points and points outside [min_range_m, max_range_m] from the sensor,
/// keeping the per-point arrays aligned; per-point arrays of the wrong length are cleared.
SanitizeReport sanitize(LidarFrame& scan, double min_range_m, double max_range_m);

}  // namespace orchard::mapping::io
