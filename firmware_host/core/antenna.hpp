#pragma once
/// Dual-antenna geometry: the base pose from the primary antenna position and the baseline
/// heading.

#include <cmath>

#include "common/angles.hpp"
#include "common/se2.hpp"

namespace orchard::firmware {

struct AntennaConfig {
  double primary_x_m = 0.0;        ///< primary antenna in base: forward of the centre [m]
  double primary_y_m = 0.0;        ///< left of the centre [m]
  double heading_offset_rad = 0.0; ///< baseline direction minus base x axis (CCW) [rad]
};

/// T_map_base from the primary antenna in the map frame and the true heading of the baseline
/// (degrees clockwise from north).
inline common::Se2 base_pose_from_antenna(double east_m, double north_m, double heading_true_deg,
                                          const AntennaConfig& cfg) {
  const double yaw =
      common::wrap_angle(common::heading_deg_to_enu_yaw(heading_true_deg) - cfg.heading_offset_rad);
  const double c = std::cos(yaw), s = std::sin(yaw);
  // p_map_antenna = p_map_base + R(yaw) * p_base_antenna
  return {east_m - (c * cfg.primary_x_m - s * cfg.primary_y_m),
          north_m - (s * cfg.primary_x_m + c * cfg.primary_y_m), yaw};
}

}  // namespace orchard::firmware
