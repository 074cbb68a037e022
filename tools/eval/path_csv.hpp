#pragma once
/// Path files in the planner's CSV layout: header "s,x,y,yaw,kappa,v,segment", one sample a
/// line, segment as a name (row, headland_turn, transit) or its number (0, 1, 2). The planner's
/// spelling with units (s_m,x_m,y_m,yaw_rad,curvature_radpm,speed_mps,segment) is read too.

#include <string>

#include "common/path.hpp"

namespace orchard::eval {

/// Reads a path CSV; throws std::runtime_error naming the file, line and column.
common::Path read_path_csv(const std::string& path);
/// Writes it (via a temporary file renamed into place).
void write_path_csv(const std::string& path, const common::Path& p);

}  // namespace orchard::eval
