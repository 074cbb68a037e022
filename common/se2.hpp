#pragma once
/// A planar rigid transform / pose (x, y, yaw), e.g. T_map_base.

#include <Eigen/Core>
#include <cmath>

#include "common/angles.hpp"

namespace orchard::common {

struct Se2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  /// this * other: e.g. T_map_base * T_base_sensor = T_map_sensor.
  Se2 operator*(const Se2& o) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {x_m + c * o.x_m - s * o.y_m, y_m + s * o.x_m + c * o.y_m,
            wrap_angle(yaw_rad + o.yaw_rad)};
  }
  Se2 inverse() const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {-c * x_m - s * y_m, s * x_m - c * y_m, wrap_angle(-yaw_rad)};
  }
  /// Maps a point given in this pose's child frame into its parent frame [m].
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {x_m + c * p.x() - s * p.y(), y_m + s * p.x() + c * p.y()};
  }
  Eigen::Vector2d translation() const { return {x_m, y_m}; }
};

}  // namespace orchard::common
