#include "mapping/io/lcm_convert.hpp"

#include <cmath>
#include <stdexcept>

namespace orchard::mapping::io {

LidarFrame to_frame(const orchard::point_cloud_t& msg) {
  const auto n = static_cast<std::size_t>(std::max(0, msg.num_points));
  if (msg.x.size() != n || msg.y.size() != n || msg.z.size() != n ||
      msg.intensity.size() != n || msg.ring.size() != n || msg.time_offset_s.size() != n) {
    throw std::invalid_argument("point_cloud_t " + std::to_string(msg.scan_id) +
                                ": arrays do not hold num_points entries");
  }
  LidarFrame f;
  f.utime_us = msg.utime;
  f.index = msg.scan_id;
  f.sensor = msg.sensor;
  f.points_m.resize(n);
  for (std::size_t i = 0; i < n; ++i) f.points_m[i] = Eigen::Vector3f(msg.x[i], msg.y[i], msg.z[i]);
  f.intensity = msg.intensity;
  f.ring = msg.ring;
  f.time_offset_s = msg.time_offset_s;
  f.rows = msg.rows;
  f.cols = 0;  // the message carries no column index: treat it as unorganised by column
  if (msg.pose_valid) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    Eigen::Quaterniond q(msg.pose_quat_wxyz[0], msg.pose_quat_wxyz[1], msg.pose_quat_wxyz[2],
                         msg.pose_quat_wxyz[3]);
    if (q.norm() > 1e-9 && std::isfinite(q.norm())) {
      T.linear() = q.normalized().toRotationMatrix();
      T.translation() = Eigen::Vector3d(msg.pose_xyz_m[0], msg.pose_xyz_m[1], msg.pose_xyz_m[2]);
      f.T_map_sensor = T;
    }
  }
  return f;
}

orchard::point_cloud_t to_message(const LidarFrame& f) {
  orchard::point_cloud_t m{};
  m.utime = f.utime_us;
  m.scan_id = f.index;
  m.sensor = f.sensor;
  m.rows = f.rows;
  m.cols = f.cols;
  m.num_points = static_cast<std::int32_t>(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    m.x.push_back(f.points_m[i].x());
    m.y.push_back(f.points_m[i].y());
    m.z.push_back(f.points_m[i].z());
    m.intensity.push_back(i < f.intensity.size() ? f.intensity[i] : 0.0f);
    m.ring.push_back(i < f.ring.size() ? f.ring[i] : std::int16_t{0});
    m.time_offset_s.push_back(i < f.time_offset_s.size() ? f.time_offset_s[i] : 0.0f);
  }
  m.pose_valid = f.T_map_sensor.has_value();
  m.pose_quat_wxyz[0] = 1.0;
  if (f.T_map_sensor) {
    const Eigen::Quaterniond q(f.T_map_sensor->linear());
    const Eigen::Vector3d t = f.T_map_sensor->translation();
    for (int i = 0; i < 3; ++i) m.pose_xyz_m[i] = t[i];
    m.pose_quat_wxyz[0] = q.w();
    m.pose_quat_wxyz[1] = q.x();
    m.pose_quat_wxyz[2] = q.y();
    m.pose_quat_wxyz[3] = q.z();
  }
  return m;
}

std::optional<common::Datum> datum_of_fix(const orchard::gnss_fix_t& m) {
  // Only a real fix ties its geodetic and ENU positions together (a no-fix message is zeros).
  if (m.fix_quality <= 0 || m.height_source == orchard::gnss_fix_t::HEIGHT_NONE) return std::nullopt;
  const common::Geodetic fix{m.latitude_deg, m.longitude_deg, m.height_m};
  const Eigen::Vector3d stated(m.east_m, m.north_m, m.up_m);
  if (!stated.allFinite() || !std::isfinite(fix.height_m) || std::abs(fix.latitude_deg) > 90.0 ||
      std::abs(fix.longitude_deg) > 180.0) {
    return std::nullopt;
  }
  // Move the guess by the residual in its own ENU until the fix lands on its stated position.
  common::Datum d{fix.latitude_deg, fix.longitude_deg, fix.height_m};
  for (int i = 0; i < 8; ++i) {
    const common::LocalEnu enu(d);
    const Eigen::Vector3d residual = enu.to_enu(fix) - stated;
    if (residual.norm() < 1e-4) return d;
    const common::Geodetic g = enu.to_geodetic(residual);
    if (std::abs(g.latitude_deg) > 90.0) return std::nullopt;
    d = {g.latitude_deg, g.longitude_deg, g.height_m};
  }
  return std::nullopt;
}

GnssSample to_gnss(const orchard::gnss_fix_t& msg) {
  GnssSample g;
  g.utime_us = msg.utime;
  g.p_enu_m = Eigen::Vector3d(msg.east_m, msg.north_m, msg.up_m);
  g.fix_quality = msg.fix_quality;
  if (msg.gst_valid && msg.std_east_m > 0 && msg.std_north_m > 0 && msg.std_up_m > 0) {
    g.std_enu_m = Eigen::Vector3d(msg.std_east_m, msg.std_north_m, msg.std_up_m);
  } else {
    // Typical 1-sigma by fix type when the receiver sends no GST.
    const double s = msg.fix_quality == 4 ? 0.02 : msg.fix_quality == 5 ? 0.3 : 2.0;
    g.std_enu_m = Eigen::Vector3d(s, s, 2 * s);
  }
  g.heading_valid = msg.heading_valid;
  g.yaw_enu_rad = msg.yaw_enu_rad;
  return g;
}

orchard::robot_pose_t to_pose_message(const Eigen::Isometry3d& T_map_base, std::int64_t utime_us,
                                      std::int8_t source) {
  orchard::robot_pose_t m{};
  m.utime = utime_us;
  m.x_m = T_map_base.translation().x();
  m.y_m = T_map_base.translation().y();
  m.z_m = T_map_base.translation().z();
  const Eigen::Vector3d fwd = T_map_base.linear().col(0);
  m.yaw_rad = std::atan2(fwd.y(), fwd.x());
  m.source = source;
  return m;
}

}  // namespace orchard::mapping::io
