#pragma once
/// PNG plots of a tracking run: lateral deviation against arc length, and the path with the
/// driven trajectory.

#include <span>
#include <string>

#include "tools/eval/tracking_stats.hpp"

namespace orchard::eval {

/// Lateral deviation [m] against arc length [m], coloured by segment kind, with the targets.
void plot_lateral_deviation(const std::string& png, const TrackingStats& stats,
                            const std::string& title);
/// Path (grey) and driven trajectory (blue), equal aspect.
void plot_trajectory(const std::string& png, const common::Path& path,
                     std::span<const TrajectorySample> trajectory, const std::string& title);

}  // namespace orchard::eval
