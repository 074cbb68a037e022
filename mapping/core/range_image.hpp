#pragma once
/// Range-image projection (pipeline step 1): rows are beams, columns are azimuth bins.

#include "mapping/core/types.hpp"

#include <vector>

namespace orchard::mapping {

/// A scan projected onto the sensor's beam x azimuth grid. Row 0 is the LOWEST beam (the
/// ground side), the last row the highest; column 0 starts behind the sensor (azimuth -pi)
/// and grows counter-clockwise. Each pixel keeps its nearest return.
struct RangeImage {
  int rows = 0;
  int cols = 0;
  std::vector<float> range_m;            ///< rows*cols, 0 where the pixel has no return [m]
  std::vector<Eigen::Vector3f> points;   ///< rows*cols, the pixel's point (LiDAR frame) [m]
  std::vector<float> intensity;          ///< rows*cols
  std::vector<float> time_s;             ///< rows*cols when the scan has times, else empty [s]
  std::vector<double> row_altitude_rad;  ///< beam elevation of each row, ascending [rad]
  int invalid_points = 0;                ///< NaN / infinite / out-of-range points dropped
  int valid_pixels = 0;                  ///< pixels holding a return

  int index(int row, int col) const { return row * cols + col; }
  bool valid(int row, int col) const { return range_m[static_cast<size_t>(index(row, col))] > 0.f; }
  /// Horizontal angle between adjacent columns [rad].
  double column_step_rad() const;
};

/// Projects `scan` with the sensor model. A point's row comes from its `ring` when the scan has
/// rings, otherwise from the nearest beam altitude. Throws std::invalid_argument for a bad model
/// or a ring index outside the model.
RangeImage project_to_range_image(const Scan& scan, const SensorModel& sensor);

}  // namespace orchard::mapping
