#pragma once
/// Converters between the LCM messages the mapper reads or sends and its own values.

#include <orchard/gnss_fix_t.hpp>
#include <orchard/grid_map_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>

#include <optional>
#include <string>

#include "common/geodesy.hpp"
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
/// The datum a GNSS_FIX was computed in: the point whose ENU is (0, 0, 0), given the fix's
/// geodetic position and its east/north/up (GeographicLib, iterated to 0.1 mm). nullopt for a
/// message without a fix (quality 0), a fix without a height (its up is not tied to the
/// datum's height) or non-finite numbers.
std::optional<common::Datum> datum_of_fix(const orchard::gnss_fix_t& msg);
// GRID_MAP <-> OccupancyGrid lives in lcm_adapt/convert.hpp (one converter per message).
/// A pose of the base in the map to robot_pose_t (planar part: x, y, z, yaw).
orchard::robot_pose_t to_pose_message(const Eigen::Isometry3d& T_map_base, std::int64_t utime_us,
                                      std::int8_t source);

}  // namespace orchard::mapping::io
