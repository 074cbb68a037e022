#pragma once
/// Converters from the input adapters' values to the SLAM core's, and small statistics.

#include <vector>

#include "mapping/core/types.hpp"
#include "mapping/io/lidar_frame.hpp"
#include "mapping/io/scan_source.hpp"

namespace orchard::mapping::app {

/// A sanitised frame to the core's Scan (rings kept when they index `beams` beams).
Scan to_core(const io::LidarFrame& frame, int beams);
/// A GNSS sample to the core's fix (stamp on the same microsecond clock as the frames).
GnssFix to_core(const io::GnssSample& sample);
/// The q-quantile (0..1) of values by linear interpolation; 0 for an empty list.
double percentile(std::vector<double> values, double q);

}  // namespace orchard::mapping::app
