#pragma once
/// Converters between the LCM messages the mapper reads or sends and its own values.

#include <orchard/gnss_fix_t.hpp>
#include <orchard/grid_map_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>

#include <string>

#include "common/grid_map.hpp"
#include "mapping/io/scan_source.hpp"

namespace orchard::mapping::io {

/// LIDAR_POINTS to a frame. Throws std::invalid_argument when the message's arrays do not
/// hold num_points entries (a malformed message); non-finite points are kept for sanitize().
LidarFrame to_frame(const orchard::point_cloud_t& msg);
/// A frame to LIDAR_POINTS (tests, tools).
orchard::point_cloud_t to_message(const LidarFrame& frame);
/// GNSS_FIX to a sample (the map-frame ENU fields; GST std when valid, else by fix quality).
GnssSample to_gnss(const orchard::gnss_fix_t& msg);
// GRID_MAP <-> OccupancyGrid lives in lcm_adapt/convert.hpp (one converter per message).
/// A pose of the base in the map to robot_pose_t (planar part: x, y, z, yaw).
orchard::robot_pose_t to_pose_message(const Eigen::Isometry3d& T_map_base, std::int64_t utime_us,
                                      std::int8_t source);

}  // namespace orchard::mapping::io
