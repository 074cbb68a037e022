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

}  // namespace

RowDetectionResult detect_rows(const common::OccupancyGrid& grid, const RowDetectionConfig& config) {
  RowDetectionResult r;
  std::vector<Eigen::Vector2d> pts;
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      if (grid.at(x, y) >= config.occupied_threshold) pts.push_back(grid.cell_center(x, y));
    }
  }
  if (pts.size() < 10) {
    r.reason = "the grid has too few occupied cells to detect rows";
    return r;
  }
  std::vector<Eigen::Vector2d> coarse;
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 50000);
  for (std::size_t i = 0; i < pts.size(); i += stride) coarse.push_back(pts[i]);
  const double bin = grid.resolution_m;
  const double step = config.angle_step_deg * M_PI / 180.0;
  double th = best_angle(coarse, 0.0, M_PI - step, step, bin);
  th = best_angle(pts, th - step, th + step, config.refine_step_deg * M_PI / 180.0, bin);
  Eigen::Vector2d d(std::cos(th), std::sin(th)), n(-d.y(), d.x());
  // Rows are the across-bins holding a good share of the cells (objects in the headlands or
  // lanes add a few cells to many bins and must not bridge two rows); neighbouring row bins
  // (one-bin gaps allowed) form one row.
  std::unordered_map<long, int> bins;
  for (const auto& p : pts) ++bins[static_cast<long>(std::floor(p.dot(n) / bin))];
  int max_count = 0;
  for (const auto& [k, c] : bins) max_count = std::max(max_count, c);
  std::vector<long> row_bins;
  for (const auto& [k, c] : bins) {
    if (c >= config.min_bin_fraction * max_count) row_bins.push_back(k);
  }
  std::sort(row_bins.begin(), row_bins.end());
  std::vector<std::pair<long, long>> ranges;  // [first, last] bin of each row
  for (long k : row_bins) {
    if (ranges.empty() || k - ranges.back().second > 2) ranges.push_back({k, k});
    ranges.back().second = k;
  }
  std::vector<std::vector<std::size_t>> clusters;
  for (const auto& [lo, hi] : ranges) {
    const double width = (hi - lo + 1) * bin;
    if (width > config.max_row_width_m) continue;
    // Cells across-inside the row, then the longest run along it without a big gap.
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
    if (best_last == 0 || along[best_last - 1].first - along[best_first].first < config.min_row_length_m) continue;
    clusters.emplace_back();
    for (std::size_t k = best_first; k < best_last; ++k) clusters.back().push_back(along[k].second);
  }
  // Common direction by total least squares over all rows (each centred on its own mean).
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  std::vector<Eigen::Vector2d> means;
  for (const auto& c : clusters) {
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (std::size_t k : c) m += pts[k];
    m /= static_cast<double>(c.size());
    means.push_back(m);
    for (std::size_t k : c) scatter += (pts[k] - m) * (pts[k] - m).transpose();
  }
  if (!clusters.empty()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(scatter);
    Eigen::Vector2d dir = es.eigenvectors().col(1);
    if (dir.dot(d) < 0.0) dir = -dir;
    d = dir;
    n = Eigen::Vector2d(-d.y(), d.x());
    th = std::atan2(d.y(), d.x());
  }
  std::vector<double> offsets;
  double sq_sum = 0.0;
  std::size_t sq_n = 0;
  for (std::size_t ci = 0; ci < clusters.size(); ++ci) {
    std::vector<double> along;
    const double off = means[ci].dot(n);
    for (std::size_t k : clusters[ci]) {
      along.push_back(pts[k].dot(d));
      sq_sum += (pts[k].dot(n) - off) * (pts[k].dot(n) - off);
    }
    sq_n += clusters[ci].size();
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
  if (r.rows.size() < 2) {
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
  r.fit_rms_m = std::sqrt(sq_sum / static_cast<double>(std::max<std::size_t>(1, sq_n)));
  r.direction_rad = th;
  r.ok = true;
  return r;
}

}  // namespace orchard::planner
