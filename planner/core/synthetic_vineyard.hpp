#pragma once
/// A synthetic vineyard occupancy grid for tests, benchmarks and `orchard-planner synth`: straight vine rows of a given
/// width along y, headlands at both ends, optional boxes as lane obstacles, optional posts
/// (rows as dotted trunks). Returns the grid and the row centrelines it was drawn from.

#include <Eigen/Core>
#include <vector>

#include "common/grid_map.hpp"
#include "planner/core/field.hpp"

namespace orchard::planner {

struct SyntheticVineyardSpec {
  double width_m = 132.0;        ///< extent along x [m]
  double height_m = 144.0;       ///< extent along y [m]
  double resolution_m = 0.1;     ///< [m/cell]
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  int rows = 43;                 ///< number of vine rows
  double first_row_x_m = 3.0;    ///< x of the first row's centreline [m]
  double spacing_m = 3.0;        ///< row spacing [m]
  double row_width_m = 0.4;      ///< canopy width [m]
  double headland_m = 8.0;       ///< free depth at each end (rows span [headland, height - headland]) [m]
  double post_spacing_m = 0.0;   ///< > 0: rows are posts of row_width every this many metres
  double border_m = 0.0;         ///< > 0: an occupied fence of this width around the plot [m]
  std::vector<Eigen::Vector4d> boxes{};  ///< (x0, y0, x1, y1) occupied rectangles [m]
};

struct SyntheticVineyard {
  common::OccupancyGrid grid;
  std::vector<Row> rows;
};

SyntheticVineyard make_synthetic_vineyard(const SyntheticVineyardSpec& spec);

/// The paper's 30 x 30 simulated vineyard grid (Fig. 10): 1 m cells, 9 one-cell rows 3 m
/// apart, 5 m headlands.
SyntheticVineyard make_paper_30x30_vineyard();

}  // namespace orchard::planner
