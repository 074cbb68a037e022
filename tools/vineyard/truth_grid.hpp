#pragma once
/// The world's true 2D occupancy grid: a cell is occupied when any standing surface (posts,
/// wires, trunks, canopy, bins, tractor, building, trees) occupies space above it within the
/// obstacle height band over the local ground (the mapper's band, 0.2-1.8 m by default);
/// every other cell inside the extent is free.

#include "common/grid_map.hpp"
#include "tools/vineyard/world.hpp"

namespace orchard::vineyard {

struct TruthGridConfig {
  double resolution_m = 0.1;
  double margin_m = 5.0;        ///< grid extent beyond the plot on every side [m]
  double band_low_m = 0.2;      ///< obstacle band above the local ground [m]
  double band_high_m = 1.8;
};

common::OccupancyGrid make_truth_grid(const World& world, const TruthGridConfig& config);

}  // namespace orchard::vineyard
