#include "mapping/grid/navigation_grid.hpp"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/io/zip.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace orchard::mapping::grid {
namespace {

using Grid2D = mrpt::maps::COccupancyGridMap2D;
using cell_t = Grid2D::cellType;

void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string("GridConfig.") + field + ": " + what);
}

// The range checks write each bound once, in the check and in its message alike (NaN fails).
void require_at_least(double v, double lo, const char* field) {
  std::ostringstream what;
  what << "must be >= " << lo;
  require(v >= lo, field, what.str());
}

void require_in(double v, double lo, double hi, const char* field) {
  std::ostringstream what;
  what << "must be in [" << lo << ", " << hi << "]";
  require(v >= lo && v <= hi, field, what.str());
}

/// Per-keyframe local ground on coarse cells. The low level of a cell (a low percentile of its
/// z) is ground only when the ground grown outward from the robot reaches it: from a ground
/// cell the terrain may rise by ground_step_slope per metre to a neighbour that shows its
/// ground, and across cells that show none (under canopy, behind a row) it keeps the level
/// last seen, while the rise it may then show grows by ground_unseen_slope per metre. A tree
/// crown seen over the rows, whose ground is hidden, so keeps the ground of the lane before it.
/// Finally a slope-limited lower envelope over the neighbours (ground_max_slope).
class LocalGround {
 public:
  LocalGround(const GridConfig& cfg, const std::vector<Eigen::Vector3d>& pts,
              const Eigen::Vector2d& sensor_xy, double fallback_z)
      : cell_(cfg.ground_cell_m), fallback_z_(fallback_z) {
    std::unordered_map<std::int64_t, std::vector<double>> zs;
    for (const Eigen::Vector3d& p : pts) zs[key(cell_of(p.x()), cell_of(p.y()))].push_back(p.z());
    std::unordered_map<std::int64_t, double> level;
    for (auto& [k, v] : zs) {
      if (static_cast<int>(v.size()) < cfg.ground_min_points) continue;
      const auto nth = static_cast<std::ptrdiff_t>(cfg.ground_percentile * (v.size() - 1));
      std::nth_element(v.begin(), v.begin() + nth, v.end());
      // A low level above what the terrain can reach from the robot is an overhang, not ground.
      const double lv = v[static_cast<std::size_t>(nth)];
      if (lv <= seed(cfg, k, sensor_xy)) level[k] = lv;
    }
    const std::unordered_map<std::int64_t, double> low = grow(cfg, level, sensor_xy);
    const int r = static_cast<int>(std::ceil(cfg.ground_search_radius_m / cell_));
    for (const auto& [k, unused] : zs) {
      (void)unused;
      const int cx = static_cast<int>(k >> 32);
      const int cy = static_cast<int>(static_cast<std::int32_t>(k & 0xffffffff));
      const auto own = grown_.find(k);
      double best = own != grown_.end() ? own->second : seed(cfg, k, sensor_xy);
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          if (dx * dx + dy * dy > r * r) continue;
          const auto it = low.find(key(cx + dx, cy + dy));
          if (it == low.end()) continue;
          const double d = std::sqrt(static_cast<double>(dx * dx + dy * dy)) * cell_;
          best = std::min(best, it->second + cfg.ground_max_slope * d);
        }
      }
      ground_[k] = best;
    }
  }
  /// Ground height under (x, y); `fallback` set when no ground cell was near.
  double at(double x, double y, bool& fallback) const {
    const auto it = ground_.find(key(cell_of(x), cell_of(y)));
    fallback = it == ground_.end();
    return fallback ? fallback_z_ : it->second;
  }

 private:
  int cell_of(double v) const { return static_cast<int>(std::floor(v / cell_)); }
  /// Highest ground the cell `k` can have: the robot's ground plus the seed grade [m].
  double seed(const GridConfig& cfg, std::int64_t k, const Eigen::Vector2d& sensor_xy) const {
    const int cx = static_cast<int>(k >> 32);
    const int cy = static_cast<int>(static_cast<std::int32_t>(k & 0xffffffff));
    const double d =
        std::hypot((cx + 0.5) * cell_ - sensor_xy.x(), (cy + 0.5) * cell_ - sensor_xy.y());
    return fallback_z_ + cfg.ground_seed_slope * d;
  }
  /// Grows the ground outward from the robot's cell over the cells within the ray range, in
  /// order of distance, each from its 8 neighbours already grown. Fills grown_ (every cell's
  /// ground) and returns the levels accepted as ground.
  std::unordered_map<std::int64_t, double> grow(
      const GridConfig& cfg, const std::unordered_map<std::int64_t, double>& level,
      const Eigen::Vector2d& sensor_xy) {
    const int R = static_cast<int>(std::ceil(cfg.max_ray_range_m / cell_)) + 1;
    const int n = 2 * R + 1;
    const int sx = cell_of(sensor_xy.x()), sy = cell_of(sensor_xy.y());
    std::vector<std::pair<int, int>> order;
    order.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
    for (int dy = -R; dy <= R; ++dy) {
      for (int dx = -R; dx <= R; ++dx) {
        if (dx * dx + dy * dy <= R * R) order.emplace_back(dx, dy);
      }
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
      return a.first * a.first + a.second * a.second < b.first * b.first + b.second * b.second;
    });
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double> g(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), kInf);
    std::vector<double> unseen(g.size(), 0.0);  // metres of unseen ground since the last seen
    const auto idx = [&](int dx, int dy) {
      return static_cast<std::size_t>(dy + R) * static_cast<std::size_t>(n) +
             static_cast<std::size_t>(dx + R);
    };
    std::unordered_map<std::int64_t, double> accepted;
    for (const auto& [dx, dy] : order) {
      const std::int64_t k = key(sx + dx, sy + dy);
      const auto lv = level.find(k);
      double base = kInf, bound = kInf, gap = kInf;
      if (dx == 0 && dy == 0) {
        base = fallback_z_;
        bound = fallback_z_ + cfg.ground_step_slope * cell_;
        gap = 0.0;
      } else {
        for (int ny = dy - 1; ny <= dy + 1; ++ny) {
          for (int nx = dx - 1; nx <= dx + 1; ++nx) {
            if ((nx == dx && ny == dy) || nx < -R || ny < -R || nx > R || ny > R) continue;
            const std::size_t i = idx(nx, ny);
            if (!std::isfinite(g[i])) continue;
            const double d = std::hypot(nx - dx, ny - dy) * cell_;
            base = std::min(base, g[i]);
            gap = std::min(gap, unseen[i] + d);
            bound = std::min(bound, g[i] + cfg.ground_step_slope * d +
                                        cfg.ground_unseen_slope * unseen[i]);
          }
        }
      }
      if (!std::isfinite(base)) continue;
      const std::size_t i = idx(dx, dy);
      if (lv != level.end() && lv->second <= bound) {
        g[i] = lv->second;
        unseen[i] = 0.0;
        accepted[k] = lv->second;
      } else {
        g[i] = base;  // the ground last seen, not risen
        unseen[i] = gap;
      }
      grown_[k] = g[i];
    }
    return accepted;
  }
  static std::int64_t key(int cx, int cy) {
    return (static_cast<std::int64_t>(cx) << 32) | static_cast<std::uint32_t>(cy);
  }
  double cell_;
  double fallback_z_;
  std::unordered_map<std::int64_t, double> grown_;
  std::unordered_map<std::int64_t, double> ground_;
};

}  // namespace

void GridConfig::validate() const {
  require(resolution_m > 0.0 && std::isfinite(resolution_m), "resolution_m", "must be > 0");
  require(obstacle_min_height_m < obstacle_max_height_m, "obstacle_min_height_m",
          "must be below obstacle_max_height_m");
  require(ground_cell_m > 0.0, "ground_cell_m", "must be > 0");
  require_at_least(ground_search_radius_m, 0.0, "ground_search_radius_m");
  require_at_least(ground_max_slope, 0.0, "ground_max_slope");
  require_at_least(ground_seed_slope, 0.0, "ground_seed_slope");
  require_in(ground_step_slope, 0.0, 10.0, "ground_step_slope");
  require_in(ground_unseen_slope, 0.0, 10.0, "ground_unseen_slope");
  require_in(ground_percentile, 0.0, 1.0, "ground_percentile");
  require_at_least(ground_min_points, 1, "ground_min_points");
  require(max_ray_range_m > min_ray_range_m && min_ray_range_m >= 0.0, "max_ray_range_m",
          "must exceed min_ray_range_m >= 0");
  require_at_least(ray_bins, 8, "ray_bins");
  require(update_certainty > 0.5 && update_certainty < 1.0, "update_certainty",
          "must be in (0.5, 1)");
  require(free_threshold < occupied_threshold && free_threshold > 0.0 && occupied_threshold < 1.0,
          "free_threshold", "need 0 < free_threshold < occupied_threshold < 1");
  require_at_least(margin_m, 0.0, "margin_m");
  require_at_least(fill_enclosed_m, 0.0, "fill_enclosed_m");
  require_in(occupied_evidence_weight, 1.0, 100.0, "occupied_evidence_weight");
  require_in(obstacle_dilation_m, 0.0, 1.0, "obstacle_dilation_m");
  require_in(occlusion_fill_m, 0.0, 5.0, "occlusion_fill_m");
  require_in(occlusion_min_width_m, 0.0, 10.0, "occlusion_min_width_m");
}

struct NavigationGridBuilder::Impl {
  Grid2D map;
  bool initialised = false;
  cell_t logodd_free = 1;
  cell_t logodd_occupied = 3;
  cell_t thres_free = 0;
  cell_t thres_occupied = 0;
  /// Cells behind an occluder (occlusion_fill_m), keyed by their map cell (floor(x / res),
  /// floor(y / res)) so the MRPT grid may grow under them.
  std::unordered_set<std::int64_t> occluded;
};

NavigationGridBuilder::NavigationGridBuilder(GridConfig cfg)
    : cfg_(cfg), impl_(std::make_unique<Impl>()) {
  cfg_.validate();
  // Occupied evidence `occupied_evidence_weight` times the free evidence (MRPT's own laser
  // insertion: 3).
  const int l = std::max<int>(1, Grid2D::p2l(static_cast<float>(cfg_.update_certainty)));
  impl_->logodd_free = static_cast<cell_t>(l);
  impl_->logodd_occupied = static_cast<cell_t>(std::clamp<long>(
      std::lround(cfg_.occupied_evidence_weight * l), 1, Grid2D::OCCGRID_CELLTYPE_MAX));
  impl_->thres_free = static_cast<cell_t>(Grid2D::OCCGRID_CELLTYPE_MAX - impl_->logodd_free);
  impl_->thres_occupied =
      static_cast<cell_t>(Grid2D::OCCGRID_CELLTYPE_MIN + impl_->logodd_occupied);
}

NavigationGridBuilder::~NavigationGridBuilder() = default;

namespace {

struct Bounds {
  double xmin, xmax, ymin, ymax;
};

/// Grows (or creates) the MRPT grid so it covers `b`, keeping the cell lattice.
void ensure_bounds(Grid2D& map, bool& initialised, Bounds b, double res) {
  const auto snap_down = [res](double v) { return std::floor(v / res) * res; };
  const auto snap_up = [res](double v) { return std::ceil(v / res) * res; };
  b = {snap_down(b.xmin), snap_up(b.xmax), snap_down(b.ymin), snap_up(b.ymax)};
  if (!initialised) {
    map.setSize(static_cast<float>(b.xmin), static_cast<float>(b.xmax),
                static_cast<float>(b.ymin), static_cast<float>(b.ymax), static_cast<float>(res),
                0.5f);
    initialised = true;
    return;
  }
  const double half = 0.5 * res;
  if (b.xmin >= map.getXMin() - half && b.xmax <= map.getXMax() + half &&
      b.ymin >= map.getYMin() - half && b.ymax <= map.getYMax() + half) {
    return;
  }
  map.resizeGrid(static_cast<float>(std::min<double>(b.xmin, map.getXMin())),
                 static_cast<float>(std::max<double>(b.xmax, map.getXMax())),
                 static_cast<float>(std::min<double>(b.ymin, map.getYMin())),
                 static_cast<float>(std::max<double>(b.ymax, map.getYMax())), 0.5f, false);
}

/// Distance from (px, py) to the square of half size h centred at (cx, cy) (0 inside) [m].
double square_distance(double px, double py, double cx, double cy, double h) {
  return std::hypot(std::max(0.0, std::abs(px - cx) - h), std::max(0.0, std::abs(py - cy) - h));
}

/// Cells of the segment from cell a to cell b (Bresenham), b excluded.
template <class F>
void for_cells_on_line(int x0, int y0, int x1, int y1, F&& f) {
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (x0 != x1 || y0 != y1) {
    f(x0, y0);
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

std::int64_t cell_key(double x, double y, double res) {
  return (static_cast<std::int64_t>(std::floor(x / res)) << 32) |
         static_cast<std::uint32_t>(static_cast<std::int32_t>(std::floor(y / res)));
}

/// Per azimuth bin: true when its nearest obstacle belongs to an occluder at least `min_width`
/// wide, i.e. a run of neighbouring bins (cyclic) whose nearest obstacles step by at most
/// `max_step` in range, with an arc length (sum of range x bin angle) of at least `min_width`.
std::vector<char> wide_occluder_bins(const std::vector<double>& nearest, double max_step,
                                     double min_width) {
  const std::size_t n = nearest.size();
  std::vector<char> wide(n, 0);
  const double bin_rad = 2 * std::numbers::pi / static_cast<double>(n);
  const auto linked = [&](std::size_t a, std::size_t b) {
    return std::isfinite(nearest[a]) && std::isfinite(nearest[b]) &&
           std::abs(nearest[a] - nearest[b]) <= max_step;
  };
  // Start where a run begins (the bin before is not linked), so no run wraps around the start.
  std::size_t start = 0;
  while (start < n && linked((start + n - 1) % n, start)) ++start;
  if (start == n) {  // one run all around
    for (std::size_t k = 0; k < n; ++k) wide[k] = std::isfinite(nearest[k]) ? 1 : 0;
    return wide;
  }
  std::size_t i = 0;
  while (i < n) {
    const std::size_t first = (start + i) % n;
    if (!std::isfinite(nearest[first])) {
      ++i;
      continue;
    }
    std::size_t len = 1;
    double width = nearest[first] * bin_rad;
    while (i + len < n && linked((start + i + len - 1) % n, (start + i + len) % n)) {
      width += nearest[(start + i + len) % n] * bin_rad;
      ++len;
    }
    if (width >= min_width) {
      for (std::size_t k = 0; k < len; ++k) wide[(start + i + k) % n] = 1;
    }
    i += len;
  }
  return wide;
}

}  // namespace

void NavigationGridBuilder::add_keyframe(const Eigen::Isometry3d& T_map_sensor,
                                         std::span<const Eigen::Vector3f> points_sensor) {
  const Eigen::Vector3d o = T_map_sensor.translation();
  std::vector<Eigen::Vector3d> pts;
  std::vector<double> ranges;
  pts.reserve(points_sensor.size());
  ranges.reserve(points_sensor.size());
  Bounds b{o.x(), o.x(), o.y(), o.y()};
  for (const Eigen::Vector3f& p : points_sensor) {
    ++stats_.points;
    if (!p.allFinite()) {
      ++stats_.skipped_points;
      continue;
    }
    const Eigen::Vector3d q = T_map_sensor * p.cast<double>();
    const double r = std::hypot(q.x() - o.x(), q.y() - o.y());
    if (r < cfg_.min_ray_range_m || r > cfg_.max_ray_range_m) {
      ++stats_.skipped_points;
      continue;
    }
    pts.push_back(q);
    ranges.push_back(r);
    b = {std::min(b.xmin, q.x()), std::max(b.xmax, q.x()), std::min(b.ymin, q.y()),
         std::max(b.ymax, q.y())};
  }
  if (pts.empty() || !o.allFinite()) return;
  ++stats_.keyframes;
  const double m = cfg_.margin_m + cfg_.resolution_m;
  ensure_bounds(impl_->map, impl_->initialised, {b.xmin - m, b.xmax + m, b.ymin - m, b.ymax + m},
                cfg_.resolution_m);

  const LocalGround ground(cfg_, pts, o.head<2>(), o.z() - cfg_.sensor_height_m);
  const int bins = cfg_.ray_bins;
  std::vector<double> nearest_obstacle(static_cast<std::size_t>(bins),
                                       std::numeric_limits<double>::infinity());
  std::vector<double> farthest(static_cast<std::size_t>(bins), 0.0);
  std::vector<Eigen::Vector2d> nearest_xy(static_cast<std::size_t>(bins), Eigen::Vector2d::Zero());
  std::vector<std::uint32_t> hit_cells;
  Grid2D& map = impl_->map;
  const int size_x = static_cast<int>(map.getSizeX());
  const int size_y = static_cast<int>(map.getSizeY());
  const int dilate_cells =
      static_cast<int>(std::ceil(cfg_.obstacle_dilation_m / cfg_.resolution_m - 1e-9));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d& q = pts[i];
    const double az = std::atan2(q.y() - o.y(), q.x() - o.x());
    const auto bin = static_cast<std::size_t>(
        std::clamp(static_cast<int>((az + std::numbers::pi) / (2 * std::numbers::pi) * bins), 0,
                   bins - 1));
    farthest[bin] = std::max(farthest[bin], ranges[i]);
    bool fallback = false;
    const double h = q.z() - ground.at(q.x(), q.y(), fallback);
    stats_.ground_fallback_cells += fallback ? 1 : 0;
    if (h >= cfg_.obstacle_min_height_m && h <= cfg_.obstacle_max_height_m) {
      ++stats_.obstacle_points;
      if (ranges[i] < nearest_obstacle[bin]) {
        nearest_obstacle[bin] = ranges[i];
        nearest_xy[bin] = q.head<2>();
      }
      const int hx = map.x2idx(q.x()), hy = map.y2idx(q.y());
      for (int dy = -dilate_cells; dy <= dilate_cells; ++dy) {
        for (int dx = -dilate_cells; dx <= dilate_cells; ++dx) {
          const int cx = hx + dx, cy = hy + dy;
          if (cx < 0 || cy < 0 || cx >= size_x || cy >= size_y) continue;
          if ((dx != 0 || dy != 0) &&
              square_distance(q.x(), q.y(), map.idx2x(static_cast<std::size_t>(cx)),
                              map.idx2y(static_cast<std::size_t>(cy)),
                              0.5 * cfg_.resolution_m) > cfg_.obstacle_dilation_m) {
            continue;
          }
          hit_cells.push_back(static_cast<std::uint32_t>(cx + cy * size_x));
        }
      }
    } else if (h < cfg_.obstacle_min_height_m) {
      ++stats_.ground_points;
    }
  }

  cell_t* raw = map.getRow(0);
  const int ox = map.x2idx(o.x()), oy = map.y2idx(o.y());
  for (int k = 0; k < bins; ++k) {
    const double hit = nearest_obstacle[static_cast<std::size_t>(k)];
    const double end = std::isfinite(hit) ? hit - 0.5 * cfg_.resolution_m
                                          : farthest[static_cast<std::size_t>(k)];
    if (end <= cfg_.resolution_m) continue;
    const double az = -std::numbers::pi + (k + 0.5) * 2 * std::numbers::pi / bins;
    const int ex = map.x2idx(o.x() + end * std::cos(az));
    const int ey = map.y2idx(o.y() + end * std::sin(az));
    ++stats_.rays;
    for_cells_on_line(ox, oy, ex, ey, [&](int cx, int cy) {
      Grid2D::updateCell_fast_free(static_cast<unsigned>(cx), static_cast<unsigned>(cy),
                                   impl_->logodd_free, impl_->thres_free, raw,
                                   static_cast<unsigned>(size_x));
    });
  }
  if (cfg_.occlusion_fill_m > 0.0) {
    const std::vector<char> wide =
        wide_occluder_bins(nearest_obstacle, cfg_.occlusion_fill_m, cfg_.occlusion_min_width_m);
    const double step = 0.5 * cfg_.resolution_m;
    for (std::size_t k = 0; k < wide.size(); ++k) {
      if (!wide[k]) continue;
      ++stats_.occlusion_rays;
      const Eigen::Vector2d u = (nearest_xy[k] - o.head<2>()).normalized();
      for (double t = step; t <= cfg_.occlusion_fill_m + 1e-9; t += step) {
        const Eigen::Vector2d p = nearest_xy[k] + t * u;
        impl_->occluded.insert(cell_key(p.x(), p.y(), cfg_.resolution_m));
      }
    }
  }
  std::sort(hit_cells.begin(), hit_cells.end());
  hit_cells.erase(std::unique(hit_cells.begin(), hit_cells.end()), hit_cells.end());
  for (const std::uint32_t c : hit_cells) {
    Grid2D::updateCell_fast_occupied(raw + c, impl_->logodd_occupied, impl_->thres_occupied);
  }
}

namespace {

/// True when walking from (cx, cy) by (dx, dy) meets an obstacle before a free cell, within n.
bool obstacle_ahead(const common::OccupancyGrid& g, int cx, int cy, int dx, int dy, int n) {
  for (int k = 1; k <= n; ++k) {
    const int x = cx + k * dx, y = cy + k * dy;
    if (!g.in_bounds(x, y)) return false;
    const std::int8_t v = g.at(x, y);
    if (v == common::OccupancyGrid::kOccupied) return true;
    if (v == common::OccupancyGrid::kFree) return false;
  }
  return false;
}

/// Marks unknown cells enclosed by obstacles along x or y (one pass on the unfilled grid).
void fill_enclosed(common::OccupancyGrid& g, int n) {
  if (n <= 0) return;
  const common::OccupancyGrid in = g;
  for (int cy = 0; cy < g.height; ++cy) {
    for (int cx = 0; cx < g.width; ++cx) {
      if (in.at(cx, cy) != common::OccupancyGrid::kUnknown) continue;
      const bool along_x = obstacle_ahead(in, cx, cy, 1, 0, n) && obstacle_ahead(in, cx, cy, -1, 0, n);
      const bool along_y = obstacle_ahead(in, cx, cy, 0, 1, n) && obstacle_ahead(in, cx, cy, 0, -1, n);
      if (along_x || along_y) g.at(cx, cy) = common::OccupancyGrid::kOccupied;
    }
  }
}

}  // namespace

common::OccupancyGrid NavigationGridBuilder::grid() const {
  if (!impl_->initialised) return {};
  const Grid2D& map = impl_->map;
  common::OccupancyGrid g(static_cast<int>(map.getSizeX()), static_cast<int>(map.getSizeY()),
                          cfg_.resolution_m, map.getXMin(), map.getYMin());
  for (int cy = 0; cy < g.height; ++cy) {
    for (int cx = 0; cx < g.width; ++cx) {
      const double p_occupied = 1.0 - map.getCell(cx, cy);  // MRPT stores P(free)
      g.at(cx, cy) = p_occupied > cfg_.occupied_threshold ? common::OccupancyGrid::kOccupied
                     : p_occupied < cfg_.free_threshold   ? common::OccupancyGrid::kFree
                                                          : common::OccupancyGrid::kUnknown;
      if (g.at(cx, cy) == common::OccupancyGrid::kUnknown && !impl_->occluded.empty()) {
        const Eigen::Vector2d c = g.cell_center(cx, cy);
        if (impl_->occluded.count(cell_key(c.x(), c.y(), cfg_.resolution_m)) > 0) {
          g.at(cx, cy) = common::OccupancyGrid::kOccupied;
        }
      }
    }
  }
  fill_enclosed(g, static_cast<int>(std::floor(cfg_.fill_enclosed_m / cfg_.resolution_m + 1e-9)));
  return g;
}

std::vector<std::uint8_t> NavigationGridBuilder::mrpt_gridmap_gz() const {
  if (!impl_->initialised) throw std::runtime_error("MRPT gridmap: no keyframe in the grid yet");
  mrpt::io::CMemoryStream mem;
  auto arch = mrpt::serialization::archiveFrom(mem);
  arch << impl_->map;
  const auto* raw = static_cast<const std::uint8_t*>(mem.getRawBufferData());
  const std::vector<std::uint8_t> plain(raw, raw + mem.getTotalBytesCount());
  std::vector<std::uint8_t> gz;
  if (!mrpt::io::zip::compress_gz_data_block(plain, gz, 6))
    throw std::runtime_error("MRPT gridmap: gzip compression failed");
  return gz;
}

}  // namespace orchard::mapping::grid
