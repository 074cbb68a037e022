#pragma once
/// A simulated Ouster OS1 (64 beams, 1024 x 10 Hz by default) from the sensor's metadata:
/// beam altitude and azimuth angles, the beam-origin offset and lidar_to_sensor_transform as
/// Ouster's own software uses them (point = n (cos e, sin e, 0) + (range - n) dir), each
/// column fired at its own time from the sensor pose at that time (motion distortion), range
/// noise, range limits by reflectivity, dropouts and intensity by surface.

#include <Eigen/Geometry>

#include <cstdint>
#include <functional>
#include <vector>

#include "common/ouster_metadata.hpp"
#include "tools/vineyard/raycast.hpp"

namespace orchard::vineyard {

struct LidarConfig {
  double range_noise_sigma_m = 0.015;  ///< 1-sigma range noise [m]
  double max_range_m = 120.0;          ///< range for an 80 %-reflective target [m]
  double min_range_m = 0.5;            ///< returns closer than this are dropped [m]
  double dropout_probability = 0.005;  ///< chance that a return is lost
  double intensity_noise = 0.05;       ///< relative intensity noise
  /// Sensor frame (Ouster "sensor" frame) in the base frame: 1 m above the ground.
  Eigen::Vector3d mount_xyz_m{0.0, 0.0, 1.0};
  Eigen::Vector3d mount_rpy_rad{0.0, 0.0, 0.0};
  uint64_t seed = 7;
  int threads = 2;                     ///< worker threads per scan
  /// Sweeps recorded per second [Hz]; 0: every sweep (the sensor's own rate, 10 Hz for the
  /// OS1). A lower rate records one full sweep every 1/record_rate_hz s (each sweep still
  /// spins in the sensor's period) and skips the ones between: fewer, farther-apart sweeps
  /// for long drives. Must not exceed the sensor's rate.
  double record_rate_hz = 0.0;
};

/// Start times [s] of the recorded sweeps of a drive of `duration_s`: 0, interval, 2 interval,
/// ... for every sweep that ends within the drive (a sweep lasts `sweep_period_s`), at most
/// `max_sweeps` of them (0: no limit).
std::vector<double> sweep_start_times_s(double duration_s, double sweep_period_s,
                                        double interval_s, int64_t max_sweeps = 0);

/// One sweep, organised rows x cols in destaggered order (index = ring * cols + column), the
/// column of a pixel as Ouster's destagger would place it. A pixel without a return has
/// range 0 and point (0, 0, 0).
struct Scan {
  int64_t index = 0;
  double t_start_s = 0.0;             ///< time of column 0 [s]
  double t_end_s = 0.0;               ///< time just after the last column [s]
  int rows = 0, cols = 0;
  Eigen::Isometry3d T_map_sensor_start = Eigen::Isometry3d::Identity();
  std::vector<float> xyz;             ///< 3 per pixel, sensor frame at the pixel's time [m]
  std::vector<float> range_m;         ///< Ouster range (from the lidar origin) [m]
  std::vector<float> intensity;       ///< reflectivity-like, 0..255
  std::vector<float> time_s;          ///< time after t_start_s [s]
  std::vector<uint16_t> measurement_id;  ///< firing column
  std::vector<uint8_t> material;      ///< ground-truth surface class (Material)

  std::size_t size() const { return range_m.size(); }
  std::size_t returns() const;
};

/// A nominal OS1-64 (1024 x 10, LEGACY) for machines without a real metadata file: beam
/// altitudes evenly spaced over the OS1's +-16.6 deg, the four-column azimuth stagger of the
/// real sensor (+3.1, +1.0, -1.1, -3.2 deg) and Ouster's default beam origin and transform.
common::OusterMetadata nominal_os1_64_metadata();

/// Sensor pose in the map frame at a time; supplied by the drive.
using SensorPoseFn = std::function<Eigen::Isometry3d(double t_s)>;

class OusterLidar {
 public:
  OusterLidar(const common::OusterMetadata& metadata, const LidarConfig& config);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double sweep_period_s() const { return 1.0 / frequency_hz_; }
  /// Time between the starts of recorded sweeps [s]: the sweep period, or 1/record_rate_hz.
  double record_interval_s() const {
    return config_.record_rate_hz > 0.0 ? 1.0 / config_.record_rate_hz : sweep_period_s();
  }
  /// Time between columns [s].
  double column_period_s() const { return sweep_period_s() / cols_; }
  const LidarConfig& config() const { return config_; }
  const common::OusterMetadata& metadata() const { return meta_; }
  /// Base-to-sensor transform from the mount config.
  Eigen::Isometry3d T_base_sensor() const { return T_base_sensor_; }

  /// Beam origin and unit direction of (row, firing column) in the sensor frame.
  Eigen::Vector3f beam_origin(int row, int col) const;
  Eigen::Vector3f beam_direction(int row, int col) const;
  /// Destaggered column of a firing column for a row.
  int destaggered_column(int row, int col) const;

  /// Generates sweep `index` starting at t_start_s; `T_map_sensor(t)` gives the pose.
  Scan scan(const Scene& scene, int64_t index, double t_start_s,
            const SensorPoseFn& T_map_sensor) const;

 private:
  void scan_columns(const Scene& scene, const std::vector<Eigen::Isometry3f>& poses, int c0,
                    int c1, Scan& out) const;

  common::OusterMetadata meta_;
  LidarConfig config_;
  int rows_ = 0, cols_ = 0;
  double frequency_hz_ = 10.0;
  Eigen::Isometry3d T_base_sensor_;
  std::vector<float> origin_;  ///< 3 per (col, row), sensor frame
  std::vector<float> dir_;     ///< 3 per (col, row), sensor frame
  std::vector<int> shift_;
};

}  // namespace orchard::vineyard
