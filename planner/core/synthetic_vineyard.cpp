#include "planner/core/synthetic_vineyard.hpp"

#include <cmath>

namespace orchard::planner {

SyntheticVineyard make_synthetic_vineyard(const SyntheticVineyardSpec& spec) {
  SyntheticVineyard v;
  const int w = static_cast<int>(std::lround(spec.width_m / spec.resolution_m));
  const int h = static_cast<int>(std::lround(spec.height_m / spec.resolution_m));
  v.grid = common::OccupancyGrid(w, h, spec.resolution_m, spec.origin_x_m, spec.origin_y_m,
                                 common::OccupancyGrid::kFree);
  const double y0 = spec.origin_y_m + spec.headland_m;
  const double y1 = spec.origin_y_m + spec.height_m - spec.headland_m;
  for (int i = 0; i < spec.rows; ++i) {
    const double x = spec.origin_x_m + spec.first_row_x_m + i * spec.spacing_m;
    const double hw = 0.5 * spec.row_width_m;
    if (spec.post_spacing_m > 0.0) {
      for (double y = y0; y <= y1 + 1e-9; y += spec.post_spacing_m) {
        v.grid.fill_rect_m(x - hw, y - hw, x + hw, y + hw, common::OccupancyGrid::kOccupied);
      }
    } else {
      v.grid.fill_rect_m(x - hw, y0, x + hw, y1, common::OccupancyGrid::kOccupied);
    }
    v.rows.push_back({"row_" + std::to_string(i), {{x, y0}, {x, y1}}});
  }
  if (spec.border_m > 0.0) {
    const double b = spec.border_m, ox = spec.origin_x_m, oy = spec.origin_y_m;
    const double ex = ox + spec.width_m, ey = oy + spec.height_m;
    v.grid.fill_rect_m(ox, oy, ex, oy + b, common::OccupancyGrid::kOccupied);
    v.grid.fill_rect_m(ox, ey - b, ex, ey, common::OccupancyGrid::kOccupied);
    v.grid.fill_rect_m(ox, oy, ox + b, ey, common::OccupancyGrid::kOccupied);
    v.grid.fill_rect_m(ex - b, oy, ex, ey, common::OccupancyGrid::kOccupied);
  }
  for (const auto& b : spec.boxes) v.grid.fill_rect_m(b[0], b[1], b[2], b[3], common::OccupancyGrid::kOccupied);
  return v;
}

SyntheticVineyard make_paper_30x30_vineyard() {
  // Rows one cell (0.9 m) wide.
  return make_synthetic_vineyard({.width_m = 30.0, .height_m = 30.0, .resolution_m = 1.0, .rows = 9,
                                  .first_row_x_m = 3.5, .spacing_m = 3.0, .row_width_m = 0.9,
                                  .headland_m = 5.0});
}

}  // namespace orchard::planner
