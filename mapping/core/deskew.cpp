#include "mapping/core/odometry.hpp"

#include <algorithm>

namespace orchard::mapping {

Scan deskew(const Scan& scan, const Eigen::Isometry3d& T_start_end, double period_s) {
  if (scan.time_s.size() != scan.points_lidar.size() || period_s <= 0.0) return scan;
  Scan out = scan;
  const Eigen::Quaterniond q_end(T_start_end.linear());
  const Eigen::Quaterniond q_id = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d t_end = T_start_end.translation();
  for (size_t i = 0; i < scan.points_lidar.size(); ++i) {
    // Constant velocity: the pose at time t is the interpolation s = t / period of the sweep.
    const double s = std::clamp(static_cast<double>(scan.time_s[i]) / period_s, 0.0, 1.5);
    const Eigen::Quaterniond q = q_id.slerp(s, q_end);
    const Eigen::Vector3d p = q * scan.points_lidar[i].cast<double>() + s * t_end;
    out.points_lidar[i] = p.cast<float>();
  }
  return out;
}

}  // namespace orchard::mapping
