#pragma once
/// Path CSV files, the one reader and writer of the project (the planner writes them, the
/// simulator drives them, the evaluator scores against them). One sample a line, header
/// "s_m,x_m,y_m,yaw_rad,curvature_radpm,speed_mps,segment", segment as a name from
/// common::to_string (row, headland_turn, transit). The reader also takes the short header
/// "s,x,y,yaw,kappa,v,segment", columns in any order, the segment as its number (0, 1, 2),
/// blank lines and '#' comment lines.

#include <string>

#include "common/path.hpp"

namespace orchard::common {

/// Writes `p` (ten significant digits) through a temporary file renamed into place; throws
/// std::runtime_error naming the file.
void write_path_csv(const std::string& path, const Path& p);
/// Reads a path CSV and checks it with validate_path; throws std::runtime_error naming the
/// file, the line and the column.
Path read_path_csv(const std::string& path);

}  // namespace orchard::common
