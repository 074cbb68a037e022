#pragma once
/// The robot, described once (config/robot.yaml, installed as /etc/orchard/robot.yaml): frames
/// and extrinsics, footprint, turning radius, speed and acceleration limits, chassis bus. Every
/// process (controller, mapper, planner, sim, vineyard, replay, mission) reads it; their own
/// YAMLs keep only their tuning. The defaults here equal the shipped file (a test proves it).

#include <Eigen/Geometry>
#include <string>

#include "common/config.hpp"

namespace orchard::description {

/// A rigid transform as written in YAML: translation and roll/pitch/yaw (applied Z*Y*X).
struct Pose3 {
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();   ///< [m]
  Eigen::Vector3d rpy_rad = Eigen::Vector3d::Zero(); ///< roll, pitch, yaw [rad]
  Eigen::Isometry3d isometry() const;
};

struct RobotDescription {
  // frames: the base frame is x forward, y left, z up, origin on the ground at the centre.
  Pose3 T_base_lidar{Eigen::Vector3d(0.0, 0.0, 1.0), Eigen::Vector3d::Zero()};  ///< the paper's mount
  Eigen::Vector3d primary_antenna_base_m{-0.5, 0.0, 0.8};   ///< RTK position antenna [m]
  Eigen::Vector3d secondary_antenna_base_m{0.5, 0.0, 0.8};  ///< heading antenna [m]
  double heading_offset_deg = 0.0;  ///< antenna baseline direction minus the chassis axis (CCW) [deg]
  // footprint and turning
  double length_m = 1.0;            ///< footprint length [m]
  double width_m = 0.7;             ///< footprint width [m]
  double track_width_m = 0.55;      ///< track centre spacing [m]
  double r_min_m = 0.9;             ///< minimum turning radius the paths respect [m]
  // limits (what the chassis may be commanded)
  double max_speed_mps = 1.5;       ///< [m/s]
  double max_yaw_rate_radps = 1.0;  ///< [rad/s]
  double accel_mps2 = 0.5;          ///< [m/s^2]
  double decel_mps2 = 1.0;          ///< [m/s^2]
  // chassis bus
  std::string can_endpoint = "can0";       ///< SocketCAN interface or unix:/path (simulator)
  std::string chassis_protocol = "agilex_v2";

  double half_width_m() const { return 0.5 * width_m; }
  double heading_offset_rad() const;
};

/// Reads every key the reader has (absent keys keep their values); throws common::ConfigError
/// naming file, line and key for malformed or out-of-range values.
void read_robot(const common::ConfigReader& reader, RobotDescription& robot);

}  // namespace orchard::description
