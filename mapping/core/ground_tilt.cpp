#include "mapping/core/ground_tilt.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace orchard::mapping {
namespace {

constexpr int kHalf = 1 << 15;  // cell index offset: keys pack (ix, iy) in 16 bits each

std::int32_t cell_key(int ix, int iy) {
  return static_cast<std::int32_t>(((ix + kHalf) & 0xffff) << 16 | ((iy + kHalf) & 0xffff));
}

int cell_index(double v, double cell_m) { return static_cast<int>(std::floor(v / cell_m)); }

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("GroundTiltConfig.") + what);
}

}  // namespace

void GroundTiltConfig::validate() const {
  require(std::isfinite(cell_m) && cell_m > 0.01, "cell_m: must be > 0.01");
  require(std::isfinite(min_range_m) && min_range_m >= 0, "min_range_m: must be >= 0");
  require(std::isfinite(max_range_m) && max_range_m > min_range_m &&
              max_range_m / cell_m < kHalf - 1,
          "max_range_m: must exceed min_range_m (and stay within 32767 cells)");
  require(min_cell_points >= 1, "min_cell_points: must be >= 1");
  require(cell_percentile >= 0 && cell_percentile <= 1, "cell_percentile: must be in [0, 1]");
  require(std::isfinite(max_residual_m) && max_residual_m > 0, "max_residual_m: must be > 0");
  require(min_samples >= 3, "min_samples: must be >= 3");
  require(std::isfinite(min_spread_m) && min_spread_m >= 0, "min_spread_m: must be >= 0");
  require(std::isfinite(max_correction_rad) && max_correction_rad > 0,
          "max_correction_rad: must be > 0");
  require(std::isfinite(sigma_rad) && sigma_rad > 0, "sigma_rad: must be > 0");
}

bool GroundSamples::at(double x_m, double y_m, double* z_m) const {
  const std::int32_t k = cell_key(cell_index(x_m, cell_m), cell_index(y_m, cell_m));
  const auto it = std::lower_bound(cells.begin(), cells.end(), k,
                                   [](const auto& c, std::int32_t key) { return c.first < key; });
  if (it == cells.end() || it->first != k) return false;
  *z_m = it->second;
  return true;
}

GroundSamples sample_ground(const PointCloud& points_lidar, const Eigen::Isometry3d& T_base_lidar,
                            const GroundTiltConfig& cfg) {
  GroundSamples out;
  out.cell_m = cfg.cell_m;
  const Eigen::Isometry3f T = T_base_lidar.cast<float>();
  std::unordered_map<std::int32_t, std::vector<float>> zs;
  const double r2_max = cfg.max_range_m * cfg.max_range_m;
  const double r2_min = cfg.min_range_m * cfg.min_range_m;
  for (const Eigen::Vector3f& p : points_lidar) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3f q = T * p;
    const double r2 = static_cast<double>(q.x()) * q.x() + static_cast<double>(q.y()) * q.y();
    if (r2 > r2_max || r2 < r2_min) continue;
    zs[cell_key(cell_index(q.x(), cfg.cell_m), cell_index(q.y(), cfg.cell_m))].push_back(q.z());
  }
  out.cells.reserve(zs.size());
  for (auto& [k, v] : zs) {
    if (static_cast<int>(v.size()) < cfg.min_cell_points) continue;
    const auto nth = static_cast<std::ptrdiff_t>(cfg.cell_percentile * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + nth, v.end());
    out.cells.emplace_back(k, v[static_cast<std::size_t>(nth)]);
  }
  std::sort(out.cells.begin(), out.cells.end());
  out.cells.shrink_to_fit();
  return out;
}

TiltEstimate estimate_tilt(const GroundSamples& own, const Eigen::Isometry3d& T_map_base,
                           const std::vector<Eigen::Vector3d>& ground_map,
                           const GroundTiltConfig& cfg) {
  TiltEstimate est;
  const Eigen::Isometry3d T_base_map = T_map_base.inverse();
  // (offset x, offset y, residual): the scan's ground minus the RTK-pinned point, base frame.
  std::vector<Eigen::Vector3d> rows;
  for (const Eigen::Vector3d& g_map : ground_map) {
    const Eigen::Vector3d g = T_base_map * g_map;
    const double r = std::hypot(g.x(), g.y());
    if (r < cfg.min_range_m || r > cfg.max_range_m) continue;
    double z = 0.0;
    if (!own.at(g.x(), g.y(), &z)) continue;
    rows.emplace_back(g.x(), g.y(), z - g.z());
  }
  if (static_cast<int>(rows.size()) < cfg.min_samples) {
    est.samples = static_cast<int>(rows.size());
    est.why = "too few ground points";
    return est;
  }
  // e = a x + b y + c by least squares: first over the samples near the median residual (a
  // post or a bin in a cell is no ground), then over those near the first fit.
  std::vector<double> es;
  for (const auto& r : rows) es.push_back(r.z());
  std::nth_element(es.begin(), es.begin() + static_cast<std::ptrdiff_t>(es.size() / 2), es.end());
  Eigen::Vector3d abc(0.0, 0.0, es[es.size() / 2]);
  for (int pass = 0; pass < 2; ++pass) {
    const double gate = pass == 0 ? 2.0 * cfg.max_residual_m : cfg.max_residual_m;
    std::vector<Eigen::Vector3d> used;
    for (const auto& r : rows)
      if (std::abs(r.z() - (abc.x() * r.x() + abc.y() * r.y() + abc.z())) <= gate)
        used.push_back(r);
    est.samples = static_cast<int>(used.size());
    if (est.samples < cfg.min_samples) {
      est.why = "too few ground points";
      return est;
    }
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& r : used) mean += r.head<2>();
    mean /= static_cast<double>(used.size());
    Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
    for (const auto& r : used) spread += (r.head<2>() - mean) * (r.head<2>() - mean).transpose();
    spread /= static_cast<double>(used.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(spread);
    if (!(eig.eigenvalues().minCoeff() >= cfg.min_spread_m * cfg.min_spread_m)) {
      est.why = "ground points along one line only";
      return est;
    }
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (const auto& r : used) {
      const Eigen::Vector3d row(r.x(), r.y(), 1.0);
      A += row * row.transpose();
      b += row * r.z();
    }
    abc = A.ldlt().solve(b);
    double ss = 0.0;
    for (const auto& r : used) {
      const double e = r.z() - (abc.x() * r.x() + abc.y() * r.y() + abc.z());
      ss += e * e;
    }
    est.rms_m = std::sqrt(ss / static_cast<double>(used.size()));
  }
  if (!abc.allFinite()) {
    est.why = "fit failed";
    return est;
  }
  // In the base frame turned by a small delta about its origin, a point at (x, y) changes
  // height by -delta_x * y + delta_y * x; the fit says the reference points sit a x + b y below
  // the scan's ground, so delta = (-b, a) brings them onto it.
  est.delta_rad = Eigen::Vector2d(-abc.y(), abc.x());
  if (!(est.delta_rad.norm() <= cfg.max_correction_rad)) {
    est.why = "tilt correction too large";
    return est;
  }
  est.ok = true;
  return est;
}

}  // namespace orchard::mapping
