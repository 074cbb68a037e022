#pragma once
/// The whole generation: world, truth grid, field YAML, drive, RTK fixes, LiDAR sweeps, the
/// KITTI-style sequence and the LCM log, written into `<out>.partial/` and renamed to `<out>`
/// only when complete.

#include <cstdint>
#include <functional>
#include <string>

#include "tools/vineyard/generator_config.hpp"

namespace orchard::vineyard {

struct GenerateOptions {
  std::string out_dir;
  bool force = false;        ///< replace an existing output folder
  int64_t max_scans = 0;     ///< 0: every sweep of the drive
  bool sweeps = true;        ///< false: world, grid, field and trajectory only
};

struct GenerateSummary {
  int64_t scans = 0;
  int64_t returns = 0;             ///< returning points over all sweeps
  int64_t gnss_fixes = 0;
  int64_t lcm_events = 0;
  double drive_duration_s = 0.0;
  double drive_length_m = 0.0;
  double sweep_wall_s = 0.0;       ///< time spent casting rays [s]
  double total_wall_s = 0.0;
  std::size_t primitives = 0;
  int rows = 0;
  double grid_occupied_fraction = 0.0;
};

/// Progress: sweeps done, sweeps total.
using ProgressFn = std::function<void(int64_t done, int64_t total)>;

/// Runs the generation; throws std::runtime_error (files), std::invalid_argument (config),
/// common::OusterMetadataError (metadata).
GenerateSummary generate(const GeneratorConfig& config, const GenerateOptions& options,
                         const ProgressFn& progress = {});

}  // namespace orchard::vineyard
