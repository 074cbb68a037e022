#pragma once
/// PCD files through PCL's io: a folder of frames as a ScanSource, and the global map writer.
/// PCL types stay in the .cpp.

#include "mapping/io/scan_source.hpp"

#include <optional>
#include <string>
#include <vector>

#include "common/geodesy.hpp"

namespace orchard::mapping::io {

struct PcdConfig {
  double frame_period_s = 0.1;  ///< frame spacing when the folder has no times.txt [s]
};

/// The `*.pcd` files of a folder in name order (x, y, z and, when present, intensity; other
/// fields are ignored); an optional times.txt gives the frame times.
class PcdSource final : public FrameFilesSource {
 public:
  /// Throws std::runtime_error naming the folder when it has no .pcd file.
  explicit PcdSource(const std::string& dir, PcdConfig cfg = {});
  std::optional<LidarFrame> next() override;

 private:
  PcdConfig cfg_;
};

/// Reads one PCD file; throws std::runtime_error naming the file.
LidarFrame read_pcd(const std::string& path);

/// Writes points (and intensities when as many) as a binary PCD through a temporary file;
/// throws std::runtime_error naming the file.
/// With a datum, the header carries it as a comment line ("# datum latitude_deg=.."), which
/// PCL and other PCD readers skip.
void write_pcd(const std::string& path, const std::vector<Eigen::Vector3f>& points_m,
               const std::vector<float>& intensity = {},
               const std::optional<common::Datum>& datum = std::nullopt);
/// The datum a PCD header's comment names; nullopt when none (older files, other writers).
std::optional<common::Datum> read_pcd_datum(const std::string& path);

}  // namespace orchard::mapping::io
