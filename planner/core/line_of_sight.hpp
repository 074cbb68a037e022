#pragma once
/// Line-of-sight checks on the cost map and waypoint pruning after A*.

#include <Eigen/Core>
#include <vector>

#include "planner/core/cost_map.hpp"

namespace orchard::planner {

/// True when every cell the segment a->b passes through (exact grid traversal) is free of
/// inflated obstacles and inside the map.
bool segment_free(const CostMap& map, const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m);

/// Cell centres of an A* cell path [m].
std::vector<Eigen::Vector2d> cells_to_points(const CostMap& map,
                                             const std::vector<Eigen::Vector2i>& cells);

/// Keeps the first and last points and, greedily, only the points needed so that each kept
/// segment has line of sight.
std::vector<Eigen::Vector2d> prune_line_of_sight(const CostMap& map,
                                                 const std::vector<Eigen::Vector2d>& points_m);

}  // namespace orchard::planner
