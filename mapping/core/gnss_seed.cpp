#include "mapping/core/gnss_seed.hpp"

#include "common/angles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace orchard::mapping {

void GnssSeedConfig::validate() const {
  if (!(max_time_offset_s >= 0.0 && max_time_offset_s <= 10.0))
    throw std::invalid_argument("GnssSeedConfig.max_time_offset_s: must be in [0, 10] s, got " +
                                std::to_string(max_time_offset_s));
  if (min_quality < 0 || min_quality > 9)
    throw std::invalid_argument("GnssSeedConfig.min_quality: must be in [0, 9], got " +
                                std::to_string(min_quality));
}

namespace {

int gga_rank(int q) {
  switch (q) {
    case 4: return 4;
    case 5: return 3;
    case 2:
    case 3: return 2;
    case 1: return 1;
    default: return 0;
  }
}

}  // namespace

bool gga_quality_at_least(int q, int min) {
  return gga_rank(q) > 0 && gga_rank(q) >= gga_rank(min);
}

namespace {

template <class Fixes>
std::optional<GnssFix> interpolate_sorted(const Fixes& fixes, double t, double max_offset_s) {
  auto it = std::lower_bound(fixes.begin(), fixes.end(), t,
                             [](const GnssFix& f, double v) { return f.stamp_s < v; });
  const GnssFix* after = it != fixes.end() ? &*it : nullptr;
  const GnssFix* before = it != fixes.begin() ? &*(it - 1) : nullptr;
  if (before && after && t - before->stamp_s <= max_offset_s &&
      after->stamp_s - t <= max_offset_s && after->stamp_s > before->stamp_s) {
    const double s = (t - before->stamp_s) / (after->stamp_s - before->stamp_s);
    GnssFix out = *before;
    out.stamp_s = t;
    out.p_enu_m = (1 - s) * before->p_enu_m + s * after->p_enu_m;
    out.std_enu_m = before->std_enu_m.cwiseMax(after->std_enu_m);
    out.fix_quality = std::min(before->fix_quality, after->fix_quality);
    out.heading_valid = before->heading_valid && after->heading_valid;
    if (out.heading_valid)
      out.yaw_enu_rad = common::wrap_angle(
          before->yaw_enu_rad + s * common::angle_diff(after->yaw_enu_rad, before->yaw_enu_rad));
    return out;
  }
  const GnssFix* best = nullptr;
  if (before && t - before->stamp_s <= max_offset_s) best = before;
  if (after && after->stamp_s - t <= max_offset_s &&
      (!best || after->stamp_s - t < t - best->stamp_s))
    best = after;
  if (!best) return std::nullopt;
  return *best;
}

}  // namespace

std::optional<GnssFix> interpolate_fix(const std::vector<GnssFix>& sorted, double t,
                                       double max_offset_s) {
  return interpolate_sorted(sorted, t, max_offset_s);
}
std::optional<GnssFix> interpolate_fix(const std::deque<GnssFix>& sorted, double t,
                                       double max_offset_s) {
  return interpolate_sorted(sorted, t, max_offset_s);
}

Eigen::Isometry3d base_pose_from_fix(const Eigen::Vector3d& p_antenna_enu_m, double yaw_enu_rad,
                                     const GnssMount& mount) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(common::wrap_angle(yaw_enu_rad - mount.heading_offset_rad),
                                 Eigen::Vector3d::UnitZ())
                   .toRotationMatrix();
  T.translation() = p_antenna_enu_m - T.linear() * mount.antenna_base_m;
  return T;
}

Eigen::Isometry3d lidar_motion(const Eigen::Isometry3d& T_enu_base_prev,
                               const Eigen::Isometry3d& T_enu_base_curr,
                               const Eigen::Isometry3d& T_base_lidar) {
  return T_base_lidar.inverse() * T_enu_base_prev.inverse() * T_enu_base_curr * T_base_lidar;
}

GnssTrack::GnssTrack(GnssSeedConfig cfg, GnssMount mount) : cfg_(cfg), mount_(std::move(mount)) {
  cfg_.validate();
}

bool GnssTrack::add(const GnssFix& fix) {
  if (!cfg_.enabled || !gga_quality_at_least(fix.fix_quality, cfg_.min_quality) || !fix.heading_valid ||
      !fix.p_enu_m.allFinite() || !std::isfinite(fix.yaw_enu_rad) || !std::isfinite(fix.stamp_s))
    return false;
  // Fixes come in time order nearly always: the insertion point is found from the back.
  auto it = fixes_.end();
  while (it != fixes_.begin() && std::prev(it)->stamp_s > fix.stamp_s) --it;
  fixes_.insert(it, fix);
  return true;
}

std::optional<Eigen::Isometry3d> GnssTrack::base_pose(double t) const {
  const std::optional<GnssFix> f = interpolate_sorted(fixes_, t, cfg_.max_time_offset_s);
  if (!f || !f->heading_valid) return std::nullopt;
  return base_pose_from_fix(f->p_enu_m, f->yaw_enu_rad, mount_);
}

void GnssTrack::forget_before(double t) {
  while (!fixes_.empty() && fixes_.front().stamp_s < t) fixes_.pop_front();
}

}  // namespace orchard::mapping
