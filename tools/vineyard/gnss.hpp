#pragma once
/// Simulated dual-antenna RTK-GNSS fixes along a true trajectory: the primary antenna's
/// position (lever arm from the base) with time-correlated centimetre noise (first-order
/// Gauss-Markov, as RTK errors wander rather than jump), the baseline heading with noise, and
/// the geodetic position through the datum (common/geodesy.hpp).

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "common/geodesy.hpp"
#include "tools/vineyard/drive.hpp"

namespace orchard::vineyard {

struct GnssConfig {
  double rate_hz = 10.0;
  double sigma_horizontal_m = 0.01;   ///< 1-sigma per horizontal axis [m]
  double sigma_up_m = 0.02;           ///< [m]
  double correlation_time_s = 5.0;    ///< Gauss-Markov time constant [s]
  double heading_sigma_deg = 0.2;     ///< dual-antenna heading noise (1 m baseline) [deg]
  /// Antennas in the base frame, 1 m apart on the chassis axis; the primary is the rear one.
  Eigen::Vector3d primary_antenna_m{-0.5, 0.0, 0.8};
  Eigen::Vector3d secondary_antenna_m{0.5, 0.0, 0.8};
  uint64_t seed = 11;
};

struct GnssFix {
  double t_s = 0.0;
  common::Geodetic geodetic;                           ///< primary antenna (noisy)
  Eigen::Vector3d p_map_m = Eigen::Vector3d::Zero();  ///< primary antenna in ENU (noisy) [m]
  Eigen::Vector3d p_true_map_m = Eigen::Vector3d::Zero();  ///< without noise [m]
  double heading_true_deg = 0.0;  ///< baseline heading, clockwise from north [deg]
  double yaw_enu_rad = 0.0;       ///< same as ENU yaw [rad]
  double speed_mps = 0.0;
  double course_true_deg = 0.0;
  double std_east_m = 0.0, std_north_m = 0.0, std_up_m = 0.0;
  int fix_quality = 4;  ///< RTK fixed
  int satellites = 21;
  double hdop = 0.7;
};

/// Fixes at config.rate_hz over the whole trajectory.
std::vector<GnssFix> simulate_gnss(const Trajectory& trajectory, const common::LocalEnu& enu,
                                   const GnssConfig& config);

}  // namespace orchard::vineyard
