#include "planner/core/line_of_sight.hpp"

#include <cmath>
#include <limits>

namespace orchard::planner {

bool segment_free(const CostMap& map, const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) {
  const auto& g = map.grid();
  const double res = g.resolution_m;
  // Amanatides & Woo traversal in cell units.
  const double ax = (a_m.x() - g.origin_x_m) / res, ay = (a_m.y() - g.origin_y_m) / res;
  const double bx = (b_m.x() - g.origin_x_m) / res, by = (b_m.y() - g.origin_y_m) / res;
  int cx = static_cast<int>(std::floor(ax)), cy = static_cast<int>(std::floor(ay));
  const int ex = static_cast<int>(std::floor(bx)), ey = static_cast<int>(std::floor(by));
  const double dx = bx - ax, dy = by - ay;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double tdx = dx != 0.0 ? std::abs(1.0 / dx) : kInf;
  const double tdy = dy != 0.0 ? std::abs(1.0 / dy) : kInf;
  double tx = dx != 0.0 ? ((sx > 0 ? std::floor(ax) + 1.0 - ax : ax - std::floor(ax)) * tdx) : kInf;
  double ty = dy != 0.0 ? ((sy > 0 ? std::floor(ay) + 1.0 - ay : ay - std::floor(ay)) * tdy) : kInf;
  const int max_steps = std::abs(ex - cx) + std::abs(ey - cy) + 2;
  for (int step = 0; step <= max_steps; ++step) {
    if (map.is_blocked(cx, cy)) return false;
    if (cx == ex && cy == ey) return true;
    if (std::abs(tx - ty) < 1e-12) {
      // Exactly through a corner: both side cells count (no squeezing between diagonals).
      if (map.is_blocked(cx + sx, cy) || map.is_blocked(cx, cy + sy)) return false;
      cx += sx;
      cy += sy;
      tx += tdx;
      ty += tdy;
    } else if (tx < ty) {
      cx += sx;
      tx += tdx;
    } else {
      cy += sy;
      ty += tdy;
    }
  }
  return !map.is_blocked(ex, ey);
}

std::vector<Eigen::Vector2d> cells_to_points(const CostMap& map,
                                             const std::vector<Eigen::Vector2i>& cells) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(cells.size());
  for (const auto& c : cells) out.push_back(map.grid().cell_center(c.x(), c.y()));
  return out;
}

std::vector<Eigen::Vector2d> prune_line_of_sight(const CostMap& map,
                                                 const std::vector<Eigen::Vector2d>& points_m) {
  if (points_m.size() <= 2) return points_m;
  std::vector<Eigen::Vector2d> out{points_m.front()};
  std::size_t anchor = 0;
  while (anchor + 1 < points_m.size()) {
    // Greedy: extend while the anchor still sees the next point.
    std::size_t next = anchor + 1;
    while (next + 1 < points_m.size() && segment_free(map, points_m[anchor], points_m[next + 1])) {
      ++next;
    }
    out.push_back(points_m[next]);
    anchor = next;
  }
  return out;
}

}  // namespace orchard::planner
