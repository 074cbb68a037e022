#include "mapping/io/lidar_frame.hpp"

#include <cmath>

namespace orchard::mapping::io {
namespace {

template <class T>
bool fix_length(std::vector<T>& v, std::size_t n) {
  if (v.empty() || v.size() == n) return false;
  v.clear();
  return true;
}

template <class T>
void keep(std::vector<T>& v, const std::vector<char>& keep_mask) {
  if (v.empty()) return;
  std::size_t out = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (keep_mask[i]) v[out++] = v[i];
  }
  v.resize(out);
}

}  // namespace

SanitizeReport sanitize(LidarFrame& scan, double min_range_m, double max_range_m) {
  SanitizeReport report;
  const std::size_t n = scan.points_m.size();
  report.bad_arrays += fix_length(scan.intensity, n);
  report.bad_arrays += fix_length(scan.ring, n);
  report.bad_arrays += fix_length(scan.col, n);
  report.bad_arrays += fix_length(scan.time_offset_s, n);
  if (scan.ring.empty() || scan.col.empty()) {
    scan.rows = 0;
    scan.cols = 0;
  }
  std::vector<char> mask(n, 1);
  const double min2 = min_range_m * min_range_m;
  const double max2 = max_range_m * max_range_m;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = scan.points_m[i];
    if (!p.allFinite()) {
      mask[i] = 0;
      ++report.non_finite;
      continue;
    }
    const double r2 = p.cast<double>().squaredNorm();
    if (r2 < min2 || r2 > max2) {
      mask[i] = 0;
      ++report.out_of_range;
    }
  }
  if (report.non_finite + report.out_of_range == 0) return report;
  keep(scan.points_m, mask);
  keep(scan.intensity, mask);
  keep(scan.ring, mask);
  keep(scan.col, mask);
  keep(scan.time_offset_s, mask);
  return report;
}

}  // namespace orchard::mapping::io
