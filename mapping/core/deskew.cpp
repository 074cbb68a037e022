#include "mapping/core/odometry.hpp"

#include <algorithm>

namespace orchard::mapping {

PointCloud deskew_points(const PointCloud& points, const std::vector<float>& time_s,
                         const Eigen::Isometry3d& T_start_end, double period_s) {
  if (time_s.size() != points.size() || period_s <= 0.0) return points;
  PointCloud out(points.size());
  const Eigen::Quaterniond q_end(T_start_end.linear());
  const Eigen::Quaterniond q_id = Eigen::Quaterniond::Identity();
  const Eigen::Vector3d t_end = T_start_end.translation();
  for (size_t i = 0; i < points.size(); ++i) {
    // Constant velocity: the pose at time t is the interpolation s = t / period of the sweep.
    const double s = std::clamp(static_cast<double>(time_s[i]) / period_s, 0.0, 1.5);
    const Eigen::Quaterniond q = q_id.slerp(s, q_end);
    out[i] = (q * points[i].cast<double>() + s * t_end).cast<float>();
  }
  return out;
}

Eigen::Isometry3d scale_motion(const Eigen::Isometry3d& T, double s) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() =
      Eigen::Quaterniond::Identity().slerp(s, Eigen::Quaterniond(T.linear())).toRotationMatrix();
  out.translation() = s * T.translation();
  return out;
}

Scan deskew(const Scan& scan, const Eigen::Isometry3d& T_start_end, double period_s) {
  Scan out = scan;
  out.points_lidar = deskew_points(scan.points_lidar, scan.time_s, T_start_end, period_s);
  return out;
}

}  // namespace orchard::mapping
