#pragma once
/// SIM_TRUTH: the simulated plant's true pose and velocity as the robot_pose_t the simulator
/// publishes and the replay and evaluation tools score against. Header-only (the simulator
/// executable and the synthetic logs of the replay tests both write it).

#include <orchard/robot_pose_t.hpp>

#include <cstdint>

#include "tools/sim/vehicle_plant.hpp"

namespace orchard::sim {

inline orchard::robot_pose_t truth_message(const PlantState& s, int64_t utime_us) {
  orchard::robot_pose_t m{};
  m.utime = utime_us;
  m.x_m = s.pose.x_m;
  m.y_m = s.pose.y_m;
  m.yaw_rad = s.pose.yaw_rad;
  m.v_mps = s.v_mps;
  m.omega_radps = s.omega_radps;
  m.source = orchard::robot_pose_t::SOURCE_SIM_TRUTH;
  return m;
}

}  // namespace orchard::sim
