#include "mapping/core/range_image.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace orchard::mapping {
namespace {

/// Row of the beam nearest to `altitude` in the ascending list (binary search).
int nearest_row(const std::vector<double>& ascending, double altitude) {
  auto it = std::lower_bound(ascending.begin(), ascending.end(), altitude);
  if (it == ascending.begin()) return 0;
  if (it == ascending.end()) return static_cast<int>(ascending.size()) - 1;
  const auto hi = static_cast<int>(it - ascending.begin());
  return (altitude - ascending[static_cast<size_t>(hi - 1)] <
          ascending[static_cast<size_t>(hi)] - altitude)
             ? hi - 1
             : hi;
}

}  // namespace

double RangeImage::column_step_rad() const { return cols > 0 ? 2.0 * M_PI / cols : 0.0; }

RangeImage project_to_range_image(const Scan& scan, const SensorModel& sensor) {
  sensor.validate();
  const size_t n = scan.points_lidar.size();
  const bool has_ring = !scan.ring.empty();
  if (has_ring && scan.ring.size() != n)
    throw std::invalid_argument("Scan.ring: size differs from points_lidar");
  const bool has_intensity = scan.intensity.size() == n;
  const bool has_time = scan.time_s.size() == n;

  // Rows sorted by altitude ascending; ring id -> row.
  const auto beams = sensor.beam_altitudes_rad.size();
  std::vector<int> order(beams);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return sensor.beam_altitudes_rad[static_cast<size_t>(a)] <
           sensor.beam_altitudes_rad[static_cast<size_t>(b)];
  });
  std::vector<int> ring_to_row(beams);
  RangeImage img;
  img.rows = static_cast<int>(beams);
  img.cols = sensor.columns;
  img.row_altitude_rad.resize(beams);
  for (size_t r = 0; r < beams; ++r) {
    ring_to_row[static_cast<size_t>(order[r])] = static_cast<int>(r);
    img.row_altitude_rad[r] = sensor.beam_altitudes_rad[static_cast<size_t>(order[r])];
  }
  const auto pixels = static_cast<size_t>(img.rows) * static_cast<size_t>(img.cols);
  img.range_m.assign(pixels, 0.f);
  img.points.assign(pixels, Eigen::Vector3f::Zero());
  img.intensity.assign(pixels, 0.f);
  if (has_time) img.time_s.assign(pixels, 0.f);

  const double col_scale = img.cols / (2.0 * M_PI);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = scan.points_lidar[i];
    if (!p.allFinite()) { ++img.invalid_points; continue; }
    const float range = p.norm();
    if (range < sensor.min_range_m || range > sensor.max_range_m) { ++img.invalid_points; continue; }
    int row;
    if (has_ring) {
      if (scan.ring[i] >= beams)
        throw std::invalid_argument("Scan.ring: index " + std::to_string(scan.ring[i]) +
                                    " outside the sensor model's " + std::to_string(beams) +
                                    " beams");
      row = ring_to_row[scan.ring[i]];
    } else {
      const double altitude = std::atan2(p.z(), std::hypot(p.x(), p.y()));
      row = nearest_row(img.row_altitude_rad, altitude);
    }
    const double azimuth = std::atan2(p.y(), p.x());  // (-pi, pi]
    int col = static_cast<int>((azimuth + M_PI) * col_scale);
    col = std::clamp(col, 0, img.cols - 1);
    const auto k = static_cast<size_t>(img.index(row, col));
    if (img.range_m[k] > 0.f && img.range_m[k] <= range) continue;  // keep the nearest return
    if (img.range_m[k] == 0.f) ++img.valid_pixels;
    img.range_m[k] = range;
    img.points[k] = p;
    img.intensity[k] = has_intensity ? scan.intensity[i] : 0.f;
    if (has_time) img.time_s[k] = scan.time_s[i];
  }
  return img;
}

}  // namespace orchard::mapping
