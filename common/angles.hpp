#pragma once
/// Angle helpers. All angles are radians unless the name says otherwise.

#include <cmath>
#include <numbers>

namespace orchard::common {

inline constexpr double kPi = std::numbers::pi;

/// Wraps an angle to (-pi, pi] [rad].
inline double wrap_angle(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * kPi);  // in [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

/// Smallest signed difference a - b, wrapped to (-pi, pi] [rad].
inline double angle_diff(double a_rad, double b_rad) { return wrap_angle(a_rad - b_rad); }

inline constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

/// Compass heading (degrees clockwise from north) to ENU yaw (counter-clockwise from east) [rad].
inline double heading_deg_to_enu_yaw(double heading_deg) {
  return wrap_angle(deg_to_rad(90.0 - heading_deg));
}

/// ENU yaw [rad] to compass heading in [0, 360) [deg].
inline double enu_yaw_to_heading_deg(double yaw_rad) {
  double h = 90.0 - rad_to_deg(yaw_rad);
  h = std::fmod(h, 360.0);
  if (h < 0.0) h += 360.0;
  return h;
}

}  // namespace orchard::common
