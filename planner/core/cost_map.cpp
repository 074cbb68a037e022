#include "planner/core/cost_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace orchard::planner {
namespace {

constexpr double kFar = 1e18;  // squared distance standing in for "no obstacle"

// 1D squared distance transform of the sampled function f (Felzenszwalb & Huttenlocher 2012):
// the lower envelope of parabolas rooted at (p, f[p]).
void dt_1d(const double* f, int n, double* d, int* v, double* z) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -kInfinity;
  z[1] = kInfinity;
  auto intersect = [&](int q, int p) {
    return ((f[q] + 1.0 * q * q) - (f[p] + 1.0 * p * p)) / (2.0 * (q - p));
  };
  for (int q = 1; q < n; ++q) {
    double s = intersect(q, v[k]);
    while (s <= z[k]) {
      --k;
      s = intersect(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInfinity;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double diff = q - v[k];
    d[q] = diff * diff + f[v[k]];
  }
}

void validate(const CostMapConfig& c) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("CostMapConfig: " + what); };
  if (c.occupied_threshold < 1 || c.occupied_threshold > 100) bad("occupied_threshold must be in 1..100");
  if (!(c.robot_half_width_m > 0.0)) bad("robot_half_width_m must be positive");
  if (!(c.robot_length_m > 0.0)) bad("robot_length_m must be positive");
  if (!(c.inflation_margin_m >= 0.0)) bad("inflation_margin_m must be >= 0");
  if (!(c.clearance_weight >= 0.0)) bad("clearance_weight must be >= 0");
  if (!(c.clearance_decay_m > 0.0)) bad("clearance_decay_m must be positive");
}

}  // namespace

std::vector<float> distance_transform(int width, int height, const std::vector<uint8_t>& marked) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<double> sq(n);
  for (std::size_t i = 0; i < n; ++i) sq[i] = marked[i] ? 0.0 : kFar;
  const int longest = std::max(width, height);
  std::vector<double> f(longest), d(longest), z(longest + 1);
  std::vector<int> v(longest);
  for (int x = 0; x < width; ++x) {  // columns first, then rows (separable)
    for (int y = 0; y < height; ++y) f[y] = sq[static_cast<std::size_t>(y) * width + x];
    dt_1d(f.data(), height, d.data(), v.data(), z.data());
    for (int y = 0; y < height; ++y) sq[static_cast<std::size_t>(y) * width + x] = d[y];
  }
  std::vector<float> out(n);
  for (int y = 0; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    std::copy(sq.begin() + static_cast<std::ptrdiff_t>(row),
              sq.begin() + static_cast<std::ptrdiff_t>(row + width), f.begin());
    dt_1d(f.data(), width, d.data(), v.data(), z.data());
    for (int x = 0; x < width; ++x) {
      out[row + x] = d[x] >= 0.5 * kFar ? std::numeric_limits<float>::infinity()
                                        : static_cast<float>(std::sqrt(d[x]));
    }
  }
  return out;
}

CostMap::CostMap(const common::OccupancyGrid& grid, const CostMapConfig& config)
    : grid_(grid), config_(config) {
  common::validate_grid(grid_);
  validate(config_);
  width_ = grid_.width;
  height_ = grid_.height;
  resolution_m_ = grid_.resolution_m;
  build();
}

void CostMap::build() {
  const std::size_t n = grid_.size();
  obstacle_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int8_t v = grid_.cells[i];
    obstacle_[i] = (v < 0 && config_.unknown_is_obstacle) || v >= config_.occupied_threshold;
  }
  distance_cells_ = distance_transform(width_, height_, obstacle_);
  // Paper P2 (the robot's shape in the cost): a point robot is blocked when an obstacle cell's
  // edge is nearer than r = half-width + margin (centre distance minus half a cell, conservative
  // for the cell's extent); a free cell costs c(n) = w exp(-(d(n) - r) / lambda).
  const double inflate_m = config_.robot_half_width_m + config_.inflation_margin_m;
  blocked_.assign(n, 0);
  clearance_cost_.assign(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const double edge_m = distance_cells_[i] * resolution_m_ - 0.5 * resolution_m_;
    blocked_[i] = edge_m < inflate_m;
    if (!blocked_[i]) {
      clearance_cost_[i] = static_cast<float>(
          config_.clearance_weight * std::exp(-(edge_m - inflate_m) / config_.clearance_decay_m));
    }
  }
  // Footprint: discs along the axis, each covering its slice of the rectangle.
  const double half_w = config_.robot_half_width_m;
  footprint_discs_ = std::max(1, static_cast<int>(std::ceil(config_.robot_length_m / (2.0 * half_w))));
  footprint_disc_spacing_m_ = config_.robot_length_m / footprint_discs_;
  footprint_disc_radius_m_ = std::hypot(half_w, 0.5 * footprint_disc_spacing_m_);
}

bool CostMap::is_free_m(const Eigen::Vector2d& p_m) const {
  const auto c = grid_.world_to_cell(p_m.x(), p_m.y());
  return c && !is_blocked(c->x(), c->y());
}

double CostMap::clearance_m(const Eigen::Vector2d& p_m) const {
  const auto c = grid_.world_to_cell(p_m.x(), p_m.y());
  if (!c) return 0.0;
  // The nearest obstacle centre is distance_cells away from this cell's centre; the point may
  // be up to half a cell diagonal off the centre, and the obstacle extends half a cell.
  const double d = obstacle_distance_m(c->x(), c->y()) - resolution_m_ * (0.5 + M_SQRT1_2);
  return std::max(0.0, d);
}

bool CostMap::footprint_free(double x_m, double y_m, double yaw_rad) const {
  const Eigen::Vector2d axis(std::cos(yaw_rad), std::sin(yaw_rad));
  const Eigen::Vector2d centre(x_m, y_m);
  const double ext_x = 0.5 * config_.robot_length_m * std::abs(axis.x()) + config_.robot_half_width_m * std::abs(axis.y());
  const double ext_y = 0.5 * config_.robot_length_m * std::abs(axis.y()) + config_.robot_half_width_m * std::abs(axis.x());
  if (!grid_.contains(x_m - ext_x, y_m - ext_y) || !grid_.contains(x_m + ext_x, y_m + ext_y)) return false;
  bool discs_clear = true;  // fast, conservative: discs covering the rectangle
  for (int i = 0; i < footprint_discs_ && discs_clear; ++i) {
    const double along = -0.5 * config_.robot_length_m + (i + 0.5) * footprint_disc_spacing_m_;
    discs_clear = clearance_m(centre + along * axis) >= footprint_disc_radius_m_;
  }
  return discs_clear || footprint_cells_free(centre, axis);
}

bool CostMap::footprint_cells_free(const Eigen::Vector2d& centre, const Eigen::Vector2d& axis) const {
  // Exact: no obstacle cell square overlaps the oriented rectangle (separating axis test).
  const Eigen::Vector2d side(-axis.y(), axis.x());
  const double hl = 0.5 * config_.robot_length_m, hw = config_.robot_half_width_m;
  const double half_cell = 0.5 * resolution_m_;
  const double ext_x = hl * std::abs(axis.x()) + hw * std::abs(side.x());
  const double ext_y = hl * std::abs(axis.y()) + hw * std::abs(side.y());
  const Eigen::Vector2i lo = grid_.world_to_cell_unchecked(centre.x() - ext_x, centre.y() - ext_y);
  const Eigen::Vector2i hi = grid_.world_to_cell_unchecked(centre.x() + ext_x, centre.y() + ext_y);
  const double cell_r_axis = half_cell * (std::abs(axis.x()) + std::abs(axis.y()));
  const double cell_r_side = half_cell * (std::abs(side.x()) + std::abs(side.y()));
  for (int cy = lo.y(); cy <= hi.y(); ++cy) {
    for (int cx = lo.x(); cx <= hi.x(); ++cx) {
      if (!in_bounds(cx, cy)) return false;  // the footprint leaves the map
      if (!obstacle_[grid_.index(cx, cy)]) continue;
      const Eigen::Vector2d d = grid_.cell_center(cx, cy) - centre;
      // The bounding box already separates on the x and y axes; test the rectangle's axes.
      if (std::abs(d.dot(axis)) >= hl + cell_r_axis) continue;
      if (std::abs(d.dot(side)) >= hw + cell_r_side) continue;
      return false;
    }
  }
  return true;
}

CostMap CostMap::with_margin(double inflation_margin_m) const {
  CostMapConfig c = config_;
  c.inflation_margin_m = inflation_margin_m;
  return CostMap(grid_, c);
}

}  // namespace orchard::planner
