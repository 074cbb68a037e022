#pragma once
/// Value types shared by the SLAM pipeline: scans, GNSS fixes, the sensor model.
/// Eigen and the standard library only (no PCL in public headers).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace orchard::mapping {

/// A point list in some frame (the frame is in the variable's name: `points_lidar`).
using PointCloud = std::vector<Eigen::Vector3f>;

/// One LiDAR sweep in the sensor frame (x forward, y left, z up).
/// `ring`, `time_s` and `intensity` are optional: either empty or one entry per point.
struct Scan {
  double stamp_s = 0.0;                 ///< time of the first point of the sweep [s]
  PointCloud points_lidar;              ///< measured points in the LiDAR frame [m]
  std::vector<std::uint16_t> ring;      ///< beam index into SensorModel::beam_altitudes_rad
  std::vector<float> time_s;            ///< per-point time after stamp_s [s] (for deskew)
  std::vector<float> intensity;         ///< reflectivity / intensity (unitless)
};

/// An RTK-GNSS position of the antenna phase centre in the map's local ENU frame.
struct GnssFix {
  double stamp_s = 0.0;                 ///< receiver time on the same clock as Scan::stamp_s [s]
  Eigen::Vector3d p_enu_m = Eigen::Vector3d::Zero();  ///< antenna position, local ENU [m]
  Eigen::Vector3d std_enu_m{0.02, 0.02, 0.04};        ///< 1-sigma east, north, up (GST) [m]
  int fix_quality = 4;                  ///< GGA quality: 4 RTK fixed, 5 RTK float, ...
  bool heading_valid = false;           ///< dual-antenna heading present
  double yaw_enu_rad = 0.0;             ///< antenna baseline as ENU yaw (CCW from east) [rad]
};

/// Geometry of a spinning multi-beam LiDAR: the range image has one row per beam.
struct SensorModel {
  /// Elevation of each beam above the sensor's xy plane [rad]; index = ring id, any order.
  std::vector<double> beam_altitudes_rad;
  int columns = 1024;                   ///< azimuth bins per revolution
  double scan_period_s = 0.1;           ///< duration of one revolution [s]
  double min_range_m = 0.5;             ///< returns nearer than this are dropped [m]
  double max_range_m = 120.0;           ///< returns farther than this are dropped [m]

  /// Beams spread evenly over [fov_down, fov_up] (e.g. KITTI's HDL-64E: +2 .. -24.8 deg).
  static SensorModel uniform(int beams, double fov_up_rad, double fov_down_rad, int columns);
  /// KITTI's Velodyne HDL-64E: 64 beams, +2.0 .. -24.8 deg, 1800 columns.
  static SensorModel kitti_hdl64e();
  /// Ouster OS1-64 with its nominal uniform beams (+-16.6 deg) at `columns` per revolution;
  /// prefer the real beam_altitude_angles from the metadata when available.
  static SensorModel os1_64(int columns = 1024);
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

}  // namespace orchard::mapping
