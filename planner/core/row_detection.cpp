#include "planner/core/row_detection.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/Eigenvalues>

namespace orchard::planner {
namespace {

// Sum of squared bin counts of the projections onto the normal of angle theta: largest when
// the cells line up in thin parallel stripes.
double peakiness(const std::vector<Eigen::Vector2d>& pts, double theta, double bin_m) {
  const Eigen::Vector2d n(-std::sin(theta), std::cos(theta));
  std::unordered_map<long, int> bins;
  bins.reserve(pts.size());
  for (const auto& p : pts) ++bins[static_cast<long>(std::floor(p.dot(n) / bin_m))];
  double score = 0.0;
  for (const auto& [k, c] : bins) score += static_cast<double>(c) * c;
  return score;
}

double best_angle(const std::vector<Eigen::Vector2d>& pts, double lo, double hi, double step,
                  double bin_m) {
  double best = lo, best_score = -1.0;
  for (double th = lo; th <= hi + 1e-12; th += step) {
    const double s = peakiness(pts, th, bin_m);
    if (s > best_score) {
      best_score = s;
      best = th;
    }
  }
  return best;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::vector<Eigen::Vector2d> occupied_centres(const common::OccupancyGrid& grid, int threshold) {
  std::vector<Eigen::Vector2d> pts;
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      if (grid.at(x, y) >= threshold) pts.push_back(grid.cell_center(x, y));
    }
  }
  return pts;
}

/// Row direction: coarse search over [0, pi) on a subsample, refined on every cell [rad].
double row_direction(const std::vector<Eigen::Vector2d>& pts, double bin,
                     const RowDetectionConfig& config) {
  std::vector<Eigen::Vector2d> coarse;
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 50000);
  for (std::size_t i = 0; i < pts.size(); i += stride) coarse.push_back(pts[i]);
  const double step = config.angle_step_deg * M_PI / 180.0;
  const double th = best_angle(coarse, 0.0, M_PI - step, step, bin);
  return best_angle(pts, th - step, th + step, config.refine_step_deg * M_PI / 180.0, bin);
}

/// Rows are the across-bins holding a good share of the cells (objects in the headlands or
/// lanes add a few cells to many bins and must not bridge two rows); neighbouring row bins
/// (one-bin gaps allowed) form one row. Returns [first, last] bin of each row.
std::vector<std::pair<long, long>> row_bin_ranges(const std::vector<Eigen::Vector2d>& pts,
                                                  const Eigen::Vector2d& n, double bin,
                                                  const RowDetectionConfig& config) {
  std::unordered_map<long, int> bins;
  for (const auto& p : pts) ++bins[static_cast<long>(std::floor(p.dot(n) / bin))];
  int max_count = 0;
  for (const auto& [k, c] : bins) max_count = std::max(max_count, c);
  std::vector<long> row_bins;
  for (const auto& [k, c] : bins) {
    if (c >= config.min_bin_fraction * max_count) row_bins.push_back(k);
  }
  std::sort(row_bins.begin(), row_bins.end());
  std::vector<std::pair<long, long>> ranges;
  for (long k : row_bins) {
    if (ranges.empty() || k - ranges.back().second > 2) ranges.push_back({k, k});
    ranges.back().second = k;
  }
  return ranges;
}

/// The cells of one row's bin range: the longest run along d without a gap over
/// max_row_gap_m; empty when the row is too wide or the run too short.
std::vector<std::size_t> row_cluster(const std::vector<Eigen::Vector2d>& pts,
                                     std::pair<long, long> range, const Eigen::Vector2d& d,
                                     const Eigen::Vector2d& n, double bin,
                                     const RowDetectionConfig& config) {
  const auto [lo, hi] = range;
  if ((hi - lo + 1) * bin > config.max_row_width_m) return {};
  std::vector<std::pair<double, std::size_t>> along;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const long k = static_cast<long>(std::floor(pts[i].dot(n) / bin));
    if (k >= lo - 1 && k <= hi + 1) along.emplace_back(pts[i].dot(d), i);
  }
  std::sort(along.begin(), along.end());
  std::size_t best_first = 0, best_last = 0, run_first = 0;
  for (std::size_t k = 1; k <= along.size(); ++k) {
    if (k < along.size() && along[k].first - along[k - 1].first <= config.max_row_gap_m) continue;
    if (k - run_first > best_last - best_first) {
      best_first = run_first;
      best_last = k;
    }
    run_first = k;
  }
  if (best_last == 0 ||
      along[best_last - 1].first - along[best_first].first < config.min_row_length_m)
    return {};
  std::vector<std::size_t> cluster;
  for (std::size_t k = best_first; k < best_last; ++k) cluster.push_back(along[k].second);
  return cluster;
}

Eigen::Vector2d mean_of(const std::vector<Eigen::Vector2d>& pts,
                        const std::vector<std::size_t>& cluster) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (std::size_t k : cluster) m += pts[k];
  return m / static_cast<double>(cluster.size());
}

/// Common direction of all rows by total least squares (each row centred on its own mean),
/// oriented like `d`.
Eigen::Vector2d common_direction(const std::vector<Eigen::Vector2d>& pts,
                                 const std::vector<std::vector<std::size_t>>& clusters,
                                 const Eigen::Vector2d& d) {
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& c : clusters) {
    const Eigen::Vector2d m = mean_of(pts, c);
    for (std::size_t k : c) scatter += (pts[k] - m) * (pts[k] - m).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(scatter);
  Eigen::Vector2d dir = es.eigenvectors().col(1);
  return dir.dot(d) < 0.0 ? Eigen::Vector2d(-dir) : dir;
}

/// Each cluster as a segment along d at its mean offset; offsets and the squared fit residuals
/// are accumulated for the spacing and RMS.
void fit_rows(const std::vector<Eigen::Vector2d>& pts,
              const std::vector<std::vector<std::size_t>>& clusters, const Eigen::Vector2d& d,
              double bin, RowDetectionResult& r, std::vector<double>& offsets) {
  const Eigen::Vector2d n(-d.y(), d.x());
  double sq_sum = 0.0;
  std::size_t sq_n = 0;
  for (const auto& c : clusters) {
    std::vector<double> along;
    const double off = mean_of(pts, c).dot(n);
    for (std::size_t k : c) {
      along.push_back(pts[k].dot(d));
      sq_sum += (pts[k].dot(n) - off) * (pts[k].dot(n) - off);
    }
    sq_n += c.size();
    std::sort(along.begin(), along.end());
    // Cell centres lie half a cell inside the row's ends.
    const double a0 = along.front() - 0.5 * bin;
    const double a1 = along.back() + 0.5 * bin;
    Row row;
    row.name = "detected_" + std::to_string(r.rows.size());
    row.points_m = {off * n + a0 * d, off * n + a1 * d};
    r.rows.push_back(std::move(row));
    offsets.push_back(off);
  }
  r.fit_rms_m = std::sqrt(sq_sum / static_cast<double>(std::max<std::size_t>(1, sq_n)));
}

}  // namespace

RowDetectionResult detect_rows(const common::OccupancyGrid& grid, const RowDetectionConfig& config) {
  RowDetectionResult r;
  const std::vector<Eigen::Vector2d> pts = occupied_centres(grid, config.occupied_threshold);
  if (pts.size() < 10) {
    r.reason = "the grid has too few occupied cells to detect rows";
    return r;
  }
  const double bin = grid.resolution_m;
  double th = row_direction(pts, bin, config);
  Eigen::Vector2d d(std::cos(th), std::sin(th));
  const Eigen::Vector2d n(-d.y(), d.x());
  std::vector<std::vector<std::size_t>> clusters;
  for (const auto& range : row_bin_ranges(pts, n, bin, config)) {
    std::vector<std::size_t> c = row_cluster(pts, range, d, n, bin, config);
    if (!c.empty()) clusters.push_back(std::move(c));
  }
  if (!clusters.empty()) {
    d = common_direction(pts, clusters, d);
    th = std::atan2(d.y(), d.x());
  }
  std::vector<double> offsets;
  fit_rows(pts, clusters, d, bin, r, offsets);
  if (r.rows.size() < 2) {
    r.fit_rms_m = 0.0;
    r.reason = "found " + std::to_string(r.rows.size()) + " row(s) longer than " +
               std::to_string(config.min_row_length_m) + " m; at least two are needed";
    return r;
  }
  std::vector<double> gaps;
  for (std::size_t i = 1; i < offsets.size(); ++i) gaps.push_back(offsets[i] - offsets[i - 1]);
  r.spacing_m = median(gaps);
  double var = 0.0;
  for (double g : gaps) var += (g - r.spacing_m) * (g - r.spacing_m);
  r.spacing_stddev_m = std::sqrt(var / static_cast<double>(gaps.size()));
  r.direction_rad = th;
  r.ok = true;
  return r;
}

}  // namespace orchard::planner
