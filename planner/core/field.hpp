#pragma once
/// The field: vine rows as centreline polylines in the map frame, and the lanes between them
/// (midlines of adjacent rows plus the two outer lanes), ordered across the field.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace orchard::planner {

struct Row {
  std::string name;
  std::vector<Eigen::Vector2d> points_m;  ///< centreline, >= 2 points [m]
};

struct Lane {
  int index = 0;                          ///< 0 .. lanes-1 across the field
  std::vector<Eigen::Vector2d> points_m;  ///< from the "start" headland to the "end" headland
  double offset_m = 0.0;                  ///< signed position across the field [m]
};

struct FieldConfig {
  double lane_extension_m = 0.8;  ///< lanes continue this far past the row ends [m]
  int resample_points = 0;        ///< points per lane (0: the most points of any row, >= 2)
};

struct FieldLayout {
  std::vector<Row> rows;          ///< ordered across the field, all pointing the same way
  std::vector<Lane> lanes;        ///< rows.size() + 1 lanes
  Eigen::Vector2d direction{1.0, 0.0};  ///< unit vector along the rows (start -> end)
  Eigen::Vector2d normal{0.0, 1.0};     ///< unit vector across (left of direction)
  double spacing_m = 0.0;         ///< median distance between adjacent rows [m]
};

/// Orders the rows, builds the lanes. Throws std::invalid_argument for fewer than two rows,
/// rows with fewer than two points, or rows that cross or coincide.
FieldLayout make_field_layout(const std::vector<Row>& rows, const FieldConfig& config = {});

/// Resamples a polyline at `n` points equally spaced in arc length.
std::vector<Eigen::Vector2d> resample_polyline(const std::vector<Eigen::Vector2d>& pts, int n);

}  // namespace orchard::planner
