#pragma once
/// Makes an A* waypoint polyline smoothable under R_min: where two corners need more straight
/// than the segment between them has, the two corners are merged into the intersection of
/// their outer lines, or a vertex is dropped, whenever line of sight on the cost map allows.

#include <string>
#include <vector>

#include "planner/core/cost_map.hpp"
#include "planner/core/smoothing.hpp"

namespace orchard::planner {

struct RepairResult {
  bool ok = false;
  std::string reason;  ///< the segment that could not be fixed
  std::vector<Waypoint> waypoints;
};

/// The first and last waypoints never move. Every new segment is checked for line of sight.
RepairResult repair_for_smoothing(const CostMap& map, const std::vector<Waypoint>& polyline,
                                  const SmoothingConfig& config);

}  // namespace orchard::planner
