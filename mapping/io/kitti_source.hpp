#pragma once
/// KITTI odometry sequences: `velodyne/NNNNNN.bin` (or the .bin files directly in the folder),
/// float32 x, y, z, reflectance per point in the sensor frame; optional `times.txt` (one time
/// per frame [s]), `poses.txt` (3x4 row-major per frame, kept as T_map_sensor), per-point data
/// in `point_info/NNNNNN.bin` (orchard-vineyard: 12 bytes per point, float32 time after the
/// sweep start [s], uint16 ring (0 = top beam), uint16 destaggered column, uint8 material,
/// 3 pad bytes) or `point_times/NNNNNN.bin` (float32 times only), and `sequence.yaml` (sensor
/// description: metadata, rows, cols, T_base_sensor).

#include "mapping/io/scan_source.hpp"

#include <optional>
#include <string>
#include <vector>

namespace orchard::mapping::io {

/// What sequence.yaml says about the sensor (all optional).
struct KittiSequenceInfo {
  std::string metadata_path;     ///< Ouster metadata JSON of the simulated sensor
  int rows = 0;
  int cols = 0;
  std::optional<Eigen::Isometry3d> T_base_sensor;
};

struct KittiConfig {
  double frame_period_s = 0.1;  ///< frame spacing when there is no times.txt [s]
  bool use_poses = true;        ///< attach poses.txt rows as T_map_sensor (truth) when present
};

class KittiSource final : public FrameFilesSource {
 public:
  /// Lists the sequence; throws std::runtime_error naming the folder when it holds no .bin
  /// files, or naming file and line when times.txt / poses.txt are malformed.
  explicit KittiSource(const std::string& dir, KittiConfig cfg = {});

  std::optional<LidarFrame> next() override;
  const KittiSequenceInfo& sequence() const { return sequence_; }

 private:
  KittiConfig cfg_;
  std::vector<Eigen::Isometry3d> poses_;
  std::string point_times_dir_;
  std::string point_info_dir_;
  KittiSequenceInfo sequence_;
};

/// Reads one KITTI .bin; throws std::runtime_error naming the file when its size is not a
/// whole number of 16-byte points or it cannot be read.
std::vector<Eigen::Vector4f> read_kitti_bin(const std::string& path);
/// Reads a KITTI poses file (3x4 row-major per line); throws naming file and line.
std::vector<Eigen::Isometry3d> read_kitti_poses(const std::string& path);
/// Reads sequence.yaml; throws std::runtime_error naming file and key.
KittiSequenceInfo read_sequence_yaml(const std::string& path);
/// Reads one number per line; throws naming file and line.
std::vector<double> read_times(const std::string& path);

}  // namespace orchard::mapping::io
