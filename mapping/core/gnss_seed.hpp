#pragma once
/// RTK seeding of each sweep's registration: the base pose at a time from the GNSS fixes around
/// it (antenna position and dual-antenna heading interpolated, the lever arm taken off), and the
/// LiDAR's motion between two such poses - the initial guess of the odometry and the scan-to-map
/// match in place of constant velocity.

#include "mapping/core/types.hpp"

#include <deque>
#include <optional>
#include <vector>

namespace orchard::mapping {

struct GnssSeedConfig {
  bool enabled = true;              ///< seed from RTK when fixes are near; else constant velocity
  double max_time_offset_s = 0.15;  ///< a fix is used within this of the sweep's stamp [s]
  int min_quality = 4;              ///< worst GGA quality accepted (gga_quality_at_least)
  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// Where the robot's GNSS antennas are (robot.yaml).
struct GnssMount {
  Eigen::Vector3d antenna_base_m = Eigen::Vector3d::Zero();  ///< position antenna, base frame [m]
  double heading_offset_rad = 0.0;  ///< antenna baseline direction minus the chassis axis (CCW)
};

/// Whether GGA quality `q` is at least as good as `min`, in the order RTK fixed (4) > RTK float
/// (5) > DGPS (2) = PPS (3) > GPS (1); none (0), dead reckoning (6), manual (7) and simulation (8)
/// are never accepted. (Numerically 5 > 4, but a float fix is the worse one.)
bool gga_quality_at_least(int q, int min);

/// The fix at `t` from fixes sorted by time: linearly interpolated (position, sigma as the larger
/// of the two, heading along the shorter arc when both have one) between the two fixes around t
/// when both lie within max_offset_s; else the nearest fix within max_offset_s; else nothing.
std::optional<GnssFix> interpolate_fix(const std::vector<GnssFix>& sorted, double t,
                                       double max_offset_s);
std::optional<GnssFix> interpolate_fix(const std::deque<GnssFix>& sorted, double t,
                                       double max_offset_s);

/// The base pose in ENU from an antenna position and heading, the base taken as level (the
/// receiver gives no roll or pitch): yaw = antenna yaw - heading offset, and the base origin is
/// the antenna less the lever arm turned by that yaw.
Eigen::Isometry3d base_pose_from_fix(const Eigen::Vector3d& p_antenna_enu_m, double yaw_enu_rad,
                                     const GnssMount& mount);

/// The LiDAR's motion between two base poses (T_lidar_prev_lidar_curr).
Eigen::Isometry3d lidar_motion(const Eigen::Isometry3d& T_enu_base_prev,
                               const Eigen::Isometry3d& T_enu_base_curr,
                               const Eigen::Isometry3d& T_base_lidar);

/// The accepted fixes of a drive (quality >= min_quality, a valid heading, finite), in time order
/// whatever order they are added in; older ones can be forgotten so a long drive stays bounded.
class GnssTrack {
 public:
  GnssTrack(GnssSeedConfig cfg, GnssMount mount);
  /// Keeps the fix when it is accepted; returns whether it was.
  bool add(const GnssFix& fix);
  /// The base pose at `t` (interpolate_fix, then base_pose_from_fix), or nothing when no
  /// accepted fix lies within the configured offset.
  std::optional<Eigen::Isometry3d> base_pose(double t) const;
  /// Drops the fixes older than `t`.
  void forget_before(double t);
  std::size_t size() const { return fixes_.size(); }

 private:
  GnssSeedConfig cfg_;
  GnssMount mount_;
  std::deque<GnssFix> fixes_;
};

}  // namespace orchard::mapping
