#pragma once
/// A 2D occupancy grid in the map frame (the value type behind GRID_MAP and map_server files).
/// Cells are row-major from cell (0, 0), x fastest; cell (0, 0)'s lower-left corner sits at
/// (origin_x_m, origin_y_m). Values: -1 unknown, 0 free .. 100 occupied.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "common/geodesy.hpp"

namespace orchard::common {

struct OccupancyGrid {
  static constexpr int8_t kUnknown = -1;
  static constexpr int8_t kFree = 0;
  static constexpr int8_t kOccupied = 100;

  double resolution_m = 0.1;  ///< cell edge length [m]
  double origin_x_m = 0.0;    ///< map x of cell (0, 0)'s lower-left corner [m]
  double origin_y_m = 0.0;    ///< map y of cell (0, 0)'s lower-left corner [m]
  int width = 0;              ///< cells along x
  int height = 0;             ///< cells along y
  std::vector<int8_t> cells;  ///< width * height values, index = y * width + x
  /// The datum of the map frame the grid is in; nullopt = not stated (older files and logs).
  std::optional<Datum> datum;

  OccupancyGrid() = default;
  /// A width x height grid filled with `fill`; throws std::invalid_argument on bad sizes.
  OccupancyGrid(int width_cells, int height_cells, double resolution, double origin_x,
                double origin_y, int8_t fill = kUnknown);

  std::size_t size() const { return cells.size(); }
  bool in_bounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  std::size_t index(int cx, int cy) const {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width) +
           static_cast<std::size_t>(cx);
  }
  int8_t at(int cx, int cy) const { return cells[index(cx, cy)]; }
  int8_t& at(int cx, int cy) { return cells[index(cx, cy)]; }

  /// Extent of the grid [m].
  double width_m() const { return width * resolution_m; }
  double height_m() const { return height * resolution_m; }
  /// Map position of the centre of a cell [m].
  Eigen::Vector2d cell_center(int cx, int cy) const {
    return {origin_x_m + (cx + 0.5) * resolution_m, origin_y_m + (cy + 0.5) * resolution_m};
  }
  /// The cell containing a map point (floor), even if outside the grid.
  Eigen::Vector2i world_to_cell_unchecked(double x_m, double y_m) const;
  /// The cell containing a map point, or nullopt when the point lies outside the grid.
  std::optional<Eigen::Vector2i> world_to_cell(double x_m, double y_m) const;
  /// True when the map point lies inside the grid.
  bool contains(double x_m, double y_m) const { return world_to_cell(x_m, y_m).has_value(); }

  /// Fills the axis-aligned map rectangle [x0,x1] x [y0,y1] (cells whose centres lie inside).
  void fill_rect_m(double x0_m, double y0_m, double x1_m, double y1_m, int8_t value);
  /// Fills the cells whose centres lie within radius_m of (x, y).
  void fill_disc_m(double x_m, double y_m, double radius_m, int8_t value);
};

/// Throws std::invalid_argument naming the problem (sizes, resolution, non-finite origin,
/// cell count, values outside -1..100).
void validate_grid(const OccupancyGrid& grid);

}  // namespace orchard::common
