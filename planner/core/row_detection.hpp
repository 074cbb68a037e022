#pragma once
/// Vine rows detected in an occupancy grid: the direction that makes occupied cells' projections
/// across it peakiest, peaks as rows, each fitted as a line segment; fit and spacing reported.

#include <string>
#include <vector>

#include "common/grid_map.hpp"
#include "planner/core/field.hpp"

namespace orchard::planner {

struct RowDetectionConfig {
  int occupied_threshold = 50;     ///< cells >= this are row material (0..100)
  double min_row_length_m = 5.0;   ///< shorter clusters (posts, obstacles) are ignored [m]
  double max_row_width_m = 1.5;    ///< wider clusters are not rows [m]
  double max_row_gap_m = 2.0;      ///< a longer gap along a row ends it (headland objects) [m]
  double min_bin_fraction = 0.2;   ///< row bins hold >= this share of the fullest bin
  double angle_step_deg = 1.0;     ///< coarse search step [deg]
  double refine_step_deg = 0.05;   ///< fine search step around the best coarse angle [deg]
};

struct RowDetectionResult {
  bool ok = false;
  std::string reason;              ///< why no rows were found
  std::vector<Row> rows;           ///< ordered across the field
  double direction_rad = 0.0;      ///< row direction in the map frame [rad]
  double spacing_m = 0.0;          ///< median distance between adjacent rows [m]
  double spacing_stddev_m = 0.0;   ///< spread of the spacings [m]
  double fit_rms_m = 0.0;          ///< RMS distance of row cells to their fitted lines [m]
};

RowDetectionResult detect_rows(const common::OccupancyGrid& grid,
                               const RowDetectionConfig& config = {});

}  // namespace orchard::planner
