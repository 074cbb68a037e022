#include "mapping/core/types.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace orchard::mapping {

SensorModel SensorModel::uniform(int beams, double fov_up_rad, double fov_down_rad, int columns) {
  if (beams < 2) throw std::invalid_argument("SensorModel::uniform: beams must be >= 2");
  SensorModel m;
  m.columns = columns;
  m.beam_altitudes_rad.resize(static_cast<size_t>(beams));
  for (int i = 0; i < beams; ++i) {
    // Ring 0 is the top beam, as Velodyne KITTI tools and Ouster metadata order them.
    m.beam_altitudes_rad[static_cast<size_t>(i)] =
        fov_up_rad - (fov_up_rad - fov_down_rad) * i / (beams - 1);
  }
  return m;
}

SensorModel SensorModel::kitti_hdl64e() {
  constexpr double kDeg = M_PI / 180.0;
  SensorModel m = uniform(64, 2.0 * kDeg, -24.8 * kDeg, 1800);
  m.min_range_m = 2.5;  // the car body returns inside ~2.5 m
  m.max_range_m = 120.0;
  return m;
}

SensorModel SensorModel::os1_64(int columns) {
  constexpr double kDeg = M_PI / 180.0;
  SensorModel m = uniform(64, 16.6 * kDeg, -16.6 * kDeg, columns);
  m.min_range_m = 0.5;
  m.max_range_m = 120.0;
  return m;
}

void SensorModel::validate() const {
  if (beam_altitudes_rad.size() < 2)
    throw std::invalid_argument("SensorModel.beam_altitudes_rad: need at least 2 beams");
  for (double a : beam_altitudes_rad)
    if (!std::isfinite(a) || std::abs(a) > M_PI / 2)
      throw std::invalid_argument("SensorModel.beam_altitudes_rad: value out of [-pi/2, pi/2]");
  if (columns < 8 || columns > 16384)
    throw std::invalid_argument("SensorModel.columns: expected 8..16384, got " +
                                std::to_string(columns));
  if (!(scan_period_s > 0)) throw std::invalid_argument("SensorModel.scan_period_s: must be > 0");
  if (!(min_range_m >= 0) || !(max_range_m > min_range_m))
    throw std::invalid_argument("SensorModel.min_range_m/max_range_m: need 0 <= min < max");
}

}  // namespace orchard::mapping
