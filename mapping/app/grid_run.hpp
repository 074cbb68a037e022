#pragma once
/// The navigation grid from frames with known poses (simulator truth, RTK-only rigs, KITTI
/// poses.txt), without SLAM: checks the grid stage on its own and maps a field when poses are
/// already known.

#include <nlohmann/json.hpp>

#include <string>

#include "mapping/app/mapper_config.hpp"
#include "mapping/io/scan_source.hpp"

namespace orchard::mapping::app {

struct GridRunOptions {
  std::string out_dir;
  std::string truth_grid_yaml;    ///< optional: IoU against this map_server grid
  int every = 10;                 ///< use every n-th frame that carries a pose
  bool progress = true;
  double progress_line_period_s = 0.0;  ///< 0: a terminal bar; > 0: a plain line this often [s]
};

/// Writes grid.{yaml,pgm,gridmap} and grid_summary.json into out_dir; returns the summary.
/// Throws std::runtime_error when no frame carries a pose.
nlohmann::json run_grid_from_poses(io::ScanSource& source, const MapperConfig& cfg,
                                   const GridRunOptions& options);

}  // namespace orchard::mapping::app
