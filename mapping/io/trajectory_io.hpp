#pragma once
/// Trajectory files: KITTI (3x4 row-major pose per line) and TUM (t x y z qx qy qz qw).

#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

#include "common/geodesy.hpp"

namespace orchard::mapping::io {

struct StampedPose {
  double stamp_s = 0.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
};

/// Writes the KITTI format through a temporary file; throws std::runtime_error naming it. The
/// format has no comments: a datum goes into a sidecar `<path>.datum` (one datum line).
void write_kitti_trajectory(const std::string& path, const std::vector<StampedPose>& poses,
                            const std::optional<common::Datum>& datum = std::nullopt);
/// Writes the TUM RGB-D format through a temporary file; throws std::runtime_error naming it.
/// A datum is named in a header comment ("# datum latitude_deg=..").
void write_tum_trajectory(const std::string& path, const std::vector<StampedPose>& poses,
                          const std::optional<common::Datum>& datum = std::nullopt);
/// The datum a trajectory file names: a TUM header comment, else a `<path>.datum` sidecar;
/// nullopt when neither (older files).
std::optional<common::Datum> read_trajectory_datum(const std::string& path);
/// Reads a TUM file (comment lines '#'); throws std::runtime_error naming file and line.
std::vector<StampedPose> read_tum_trajectory(const std::string& path);

/// The rows of a text file of numbers (KITTI poses, TUM trajectories, times.txt): the first
/// `columns` whitespace-separated numbers of every line; blank lines and '#' comments are
/// skipped. Throws std::runtime_error "<path>:<line>: expected <what>" when a line has fewer
/// numbers or one is not finite, "<path>: cannot open" when it cannot be read.
std::vector<std::vector<double>> read_number_rows(const std::string& path, int columns,
                                                  const std::string& what);

}  // namespace orchard::mapping::io
