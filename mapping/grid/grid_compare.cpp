#include <algorithm>
#include <vector>

#include "mapping/grid/navigation_grid.hpp"

namespace orchard::mapping::grid {
namespace {

/// Marks cells of `mask` (truth lattice) within `k` cells of a set cell.
std::vector<char> dilate(const std::vector<char>& mask, int w, int h, int k) {
  if (k <= 0) return mask;
  std::vector<char> rows(mask.size(), 0), out(mask.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!mask[static_cast<std::size_t>(y * w + x)]) continue;
      for (int dx = std::max(0, x - k); dx <= std::min(w - 1, x + k); ++dx) {
        rows[static_cast<std::size_t>(y * w + dx)] = 1;
      }
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!rows[static_cast<std::size_t>(y * w + x)]) continue;
      for (int dy = std::max(0, y - k); dy <= std::min(h - 1, y + k); ++dy) {
        out[static_cast<std::size_t>(dy * w + x)] = 1;
      }
    }
  }
  return out;
}

}  // namespace

GridComparison compare_obstacles(const common::OccupancyGrid& estimate,
                                 const common::OccupancyGrid& truth, int tolerance_cells,
                                 int occupied_value) {
  const int w = truth.width, h = truth.height;
  std::vector<char> est(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  std::vector<char> tru(est.size(), 0);
  GridComparison c;
  std::int64_t outside = 0;
  for (int cy = 0; cy < estimate.height; ++cy) {
    for (int cx = 0; cx < estimate.width; ++cx) {
      if (estimate.at(cx, cy) < occupied_value) continue;
      const Eigen::Vector2d p = estimate.cell_center(cx, cy);
      if (const auto t = truth.world_to_cell(p.x(), p.y())) {
        est[truth.index(t->x(), t->y())] = 1;
      } else {
        ++outside;
      }
    }
  }
  for (std::size_t i = 0; i < tru.size(); ++i) tru[i] = truth.cells[i] >= occupied_value;
  const std::vector<char> est_near = dilate(est, w, h, tolerance_cells);
  const std::vector<char> tru_near = dilate(tru, w, h, tolerance_cells);
  // The truth says nothing outside its extent or where it is unknown: those cells are not
  // scored (they are reported as estimate_outside).
  std::int64_t tp = 0, fp = 0, fn = 0;
  for (std::size_t i = 0; i < tru.size(); ++i) {
    c.estimate_occupied += est[i];
    c.truth_occupied += tru[i];
    if (tru[i]) (est_near[i] ? tp : fn) += 1;
    if (est[i] && !tru_near[i] && truth.cells[i] != common::OccupancyGrid::kUnknown) ++fp;
  }
  for (std::size_t i = 0; i < tru.size(); ++i) {
    if (est[i] && truth.cells[i] == common::OccupancyGrid::kUnknown) {
      --c.estimate_occupied;
      ++outside;
    }
  }
  c.estimate_outside = outside;
  c.intersection = tp;
  c.union_cells = tp + fp + fn;
  c.iou = c.union_cells > 0 ? static_cast<double>(tp) / static_cast<double>(c.union_cells) : 0.0;
  c.recall = c.truth_occupied > 0 ? static_cast<double>(tp) / c.truth_occupied : 0.0;
  c.precision = c.estimate_occupied > 0
                    ? static_cast<double>(c.estimate_occupied - fp) / c.estimate_occupied
                    : 0.0;
  return c;
}

}  // namespace orchard::mapping::grid
