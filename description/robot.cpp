#include "description/robot.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace orchard::description {
namespace {

using common::ConfigReader;

void read_vec3(const ConfigReader& r, const std::string& key, Eigen::Vector3d& v, double limit) {
  std::vector<double> xyz{v.x(), v.y(), v.z()};
  r.read_list(key, xyz);
  if (xyz.size() != 3) r.fail(key, "expected 3 numbers");
  for (const double x : xyz) {
    if (!std::isfinite(x) || std::abs(x) > limit) {
      r.fail(key, "expected finite numbers within +-" + std::to_string(limit));
    }
  }
  v = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
}

}  // namespace

Eigen::Isometry3d Pose3::isometry() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = xyz_m;
  T.linear() = (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

double RobotDescription::heading_offset_rad() const {
  return heading_offset_deg * std::numbers::pi / 180.0;
}

void read_robot(const ConfigReader& r, RobotDescription& d) {
  read_vec3(r, "frames.T_base_lidar.xyz_m", d.T_base_lidar.xyz_m, 20.0);
  read_vec3(r, "frames.T_base_lidar.rpy_rad", d.T_base_lidar.rpy_rad, 7.0);
  read_vec3(r, "frames.primary_antenna_base_m", d.primary_antenna_base_m, 20.0);
  read_vec3(r, "frames.secondary_antenna_base_m", d.secondary_antenna_base_m, 20.0);
  r.read("frames.heading_offset_deg", d.heading_offset_deg, -360.0, 360.0);
  r.read("footprint.length_m", d.length_m, 0.1, 20.0);
  r.read("footprint.width_m", d.width_m, 0.1, 20.0);
  r.read("footprint.track_width_m", d.track_width_m, 0.05, 20.0);
  r.read("footprint.r_min_m", d.r_min_m, 0.0, 100.0);
  r.read("limits.max_speed_mps", d.max_speed_mps, 0.0, 10.0);
  r.read("limits.max_yaw_rate_radps", d.max_yaw_rate_radps, 0.01, 10.0);
  r.read("limits.accel_mps2", d.accel_mps2, 0.01, 20.0);
  r.read("limits.decel_mps2", d.decel_mps2, 0.01, 20.0);
  r.read("chassis.can_endpoint", d.can_endpoint);
  r.read("chassis.protocol", d.chassis_protocol);
  if (r.has("chassis.protocol") && d.chassis_protocol != "agilex_v2") {
    r.fail("chassis.protocol", "expected 'agilex_v2'");
  }
  if (r.has("chassis.can_endpoint") && d.can_endpoint.empty()) {
    r.fail("chassis.can_endpoint", "expected an interface name or unix:/path");
  }
  const Eigen::Vector3d baseline = d.secondary_antenna_base_m - d.primary_antenna_base_m;
  if (baseline.head<2>().norm() < 0.05) {
    r.fail("frames.secondary_antenna_base_m",
           "the antennas must be at least 5 cm apart horizontally (heading baseline)");
  }
}

}  // namespace orchard::description
