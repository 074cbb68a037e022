#pragma once
/// How the planner's failure reasons name places: one format for every point, one wording for
/// a route end the robot cannot stand on.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "planner/core/cost_map.hpp"

namespace orchard::planner {

/// "(x, y)" in metres with two decimals, e.g. "(3.50, -1.25)".
std::string xy(const Eigen::Vector2d& p_m);

/// Why a route cannot begin or end at `p_m`: "<name> (x, y) lies outside the map" or "... lies
/// inside an obstacle or its inflation"; nothing when a point robot there is free.
std::optional<std::string> why_not_free(const CostMap& map, const std::string& name,
                                        const Eigen::Vector2d& p_m);

}  // namespace orchard::planner
