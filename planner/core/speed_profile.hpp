#pragma once
/// Target speed along a sampled path: v(s) <= min(v_max(kind), sqrt(a_lat_max / |kappa|)),
/// acceleration and deceleration limits by forward and backward passes, a stop at the end.

#include <vector>

#include "common/path.hpp"

namespace orchard::planner {

struct SpeedProfileConfig {
  double cruise_speed_mps = 1.0;      ///< on rows (the paper's 1 m/s)
  double turn_speed_mps = 0.6;        ///< cap on headland turns
  double transit_speed_mps = 1.0;     ///< cap on transit
  double lateral_accel_mps2 = 0.5;    ///< v^2 * |kappa| bound [m/s^2]
  double accel_mps2 = 0.5;            ///< [m/s^2]
  double decel_mps2 = 0.5;            ///< [m/s^2]
  double start_speed_mps = 0.2;       ///< speed at the first sample (0 would never start)
};

/// Throws std::invalid_argument naming the bad field.
void validate(const SpeedProfileConfig& config);

/// Fills speed_mps of every sample (s_m must be filled and increasing). The last sample is 0.
void apply_speed_profile(std::vector<common::PathSample>& samples, const SpeedProfileConfig& config);

}  // namespace orchard::planner
