#include "common/grid_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace orchard::common {

OccupancyGrid::OccupancyGrid(int width_cells, int height_cells, double resolution,
                             double origin_x, double origin_y, int8_t fill)
    : resolution_m(resolution),
      origin_x_m(origin_x),
      origin_y_m(origin_y),
      width(width_cells),
      height(height_cells) {
  if (width_cells <= 0 || height_cells <= 0) {
    throw std::invalid_argument("OccupancyGrid: size " + std::to_string(width_cells) + " x " +
                                std::to_string(height_cells) + " must be positive");
  }
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("OccupancyGrid: resolution must be positive and finite");
  }
  cells.assign(static_cast<std::size_t>(width_cells) * static_cast<std::size_t>(height_cells),
               fill);
}

Eigen::Vector2i OccupancyGrid::world_to_cell_unchecked(double x_m, double y_m) const {
  return {static_cast<int>(std::floor((x_m - origin_x_m) / resolution_m)),
          static_cast<int>(std::floor((y_m - origin_y_m) / resolution_m))};
}

std::optional<Eigen::Vector2i> OccupancyGrid::world_to_cell(double x_m, double y_m) const {
  if (!std::isfinite(x_m) || !std::isfinite(y_m)) return std::nullopt;
  const double fx = (x_m - origin_x_m) / resolution_m;
  const double fy = (y_m - origin_y_m) / resolution_m;
  if (fx < 0.0 || fy < 0.0 || fx >= width || fy >= height) return std::nullopt;
  const Eigen::Vector2i c = world_to_cell_unchecked(x_m, y_m);
  if (!in_bounds(c.x(), c.y())) return std::nullopt;
  return c;
}

void OccupancyGrid::fill_rect_m(double x0_m, double y0_m, double x1_m, double y1_m,
                                int8_t value) {
  const double lo_x = std::min(x0_m, x1_m), hi_x = std::max(x0_m, x1_m);
  const double lo_y = std::min(y0_m, y1_m), hi_y = std::max(y0_m, y1_m);
  const int cx0 = std::max(0, static_cast<int>(std::ceil((lo_x - origin_x_m) / resolution_m - 0.5)));
  const int cx1 = std::min(width - 1, static_cast<int>(std::floor((hi_x - origin_x_m) / resolution_m - 0.5)));
  const int cy0 = std::max(0, static_cast<int>(std::ceil((lo_y - origin_y_m) / resolution_m - 0.5)));
  const int cy1 = std::min(height - 1, static_cast<int>(std::floor((hi_y - origin_y_m) / resolution_m - 0.5)));
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) at(cx, cy) = value;
  }
}

void OccupancyGrid::fill_disc_m(double x_m, double y_m, double radius_m, int8_t value) {
  const Eigen::Vector2i lo = world_to_cell_unchecked(x_m - radius_m, y_m - radius_m);
  const Eigen::Vector2i hi = world_to_cell_unchecked(x_m + radius_m, y_m + radius_m);
  for (int cy = std::max(0, lo.y()); cy <= std::min(height - 1, hi.y()); ++cy) {
    for (int cx = std::max(0, lo.x()); cx <= std::min(width - 1, hi.x()); ++cx) {
      if ((cell_center(cx, cy) - Eigen::Vector2d(x_m, y_m)).norm() <= radius_m) at(cx, cy) = value;
    }
  }
}

void validate_grid(const OccupancyGrid& grid) {
  if (grid.width <= 0 || grid.height <= 0) {
    throw std::invalid_argument("grid: size " + std::to_string(grid.width) + " x " +
                                std::to_string(grid.height) + " must be positive");
  }
  if (!(grid.resolution_m > 0.0) || !std::isfinite(grid.resolution_m)) {
    throw std::invalid_argument("grid: resolution_m must be positive and finite");
  }
  if (!std::isfinite(grid.origin_x_m) || !std::isfinite(grid.origin_y_m)) {
    throw std::invalid_argument("grid: origin must be finite");
  }
  const std::size_t expected = grid.index(0, grid.height);
  if (grid.cells.size() != expected) {
    throw std::invalid_argument("grid: " + std::to_string(grid.cells.size()) +
                                " cells for a " + std::to_string(grid.width) + " x " +
                                std::to_string(grid.height) + " grid (expected " +
                                std::to_string(expected) + ")");
  }
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    if (grid.cells[i] < -1 || grid.cells[i] > 100) {
      throw std::invalid_argument("grid: cell " + std::to_string(i) + " has value " +
                                  std::to_string(grid.cells[i]) + " outside -1..100");
    }
  }
}

}  // namespace orchard::common
