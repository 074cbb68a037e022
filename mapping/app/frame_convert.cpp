#include "mapping/app/frame_convert.hpp"

#include <algorithm>
#include <cmath>

namespace orchard::mapping::app {

Scan to_core(const io::LidarFrame& f, int beams) {
  Scan s;
  s.stamp_s = static_cast<double>(f.utime_us) * 1e-6;
  s.points_lidar = f.points_m;
  const bool rings_ok =
      f.ring.size() == f.size() &&
      std::all_of(f.ring.begin(), f.ring.end(), [beams](std::int16_t r) { return r >= 0 && r < beams; });
  if (rings_ok) s.ring.assign(f.ring.begin(), f.ring.end());
  if (f.time_offset_s.size() == f.size()) s.time_s = f.time_offset_s;
  if (f.intensity.size() == f.size()) s.intensity = f.intensity;
  return s;
}

GnssFix to_core(const io::GnssSample& g) {
  GnssFix f;
  f.stamp_s = static_cast<double>(g.utime_us) * 1e-6;
  f.p_enu_m = g.p_enu_m;
  f.std_enu_m = g.std_enu_m;
  f.fix_quality = g.fix_quality;
  f.heading_valid = g.heading_valid;
  f.yaw_enu_rad = g.yaw_enu_rad;
  return f;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace orchard::mapping::app
