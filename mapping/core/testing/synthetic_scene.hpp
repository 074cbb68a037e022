#pragma once
/// Test and benchmark helper (header-only, not installed): ray-casts a spinning LiDAR against a
/// simple analytic scene (ground plane, vertical cylinders, axis-aligned boxes), giving exact
/// range images with known ground truth. Used only by mapping/core tests and benchmarks.

#include "mapping/core/types.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace orchard::mapping::testing {

struct Cylinder {
  double x, y, radius, z_min, z_max;  ///< world frame [m]
};
struct Box {
  Eigen::Vector3d min, max;           ///< world frame [m]
};

struct Scene {
  double ground_z = 0.0;              ///< ground plane height [m]
  bool has_ground = true;
  std::vector<Cylinder> cylinders;
  std::vector<Box> boxes;

  /// Distance along unit ray (o, d) to the first hit; infinity when nothing is hit.
  double cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    double best = std::numeric_limits<double>::infinity();
    if (has_ground && d.z() < -1e-9) {
      const double t = (ground_z - o.z()) / d.z();
      if (t > 0) best = t;
    }
    for (const auto& c : cylinders) {
      const double ox = o.x() - c.x, oy = o.y() - c.y;
      const double a = d.x() * d.x() + d.y() * d.y();
      if (a < 1e-12) continue;
      const double b = 2 * (ox * d.x() + oy * d.y());
      const double cc = ox * ox + oy * oy - c.radius * c.radius;
      const double disc = b * b - 4 * a * cc;
      if (disc < 0) continue;
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      if (t <= 0 || t >= best) continue;
      const double z = o.z() + t * d.z();
      if (z >= c.z_min && z <= c.z_max) best = t;
    }
    for (const auto& bx : boxes) {
      double t0 = 0, t1 = best;
      bool hit = true;
      for (int k = 0; k < 3 && hit; ++k) {
        if (std::abs(d[k]) < 1e-12) {
          hit = o[k] >= bx.min[k] && o[k] <= bx.max[k];
          continue;
        }
        double ta = (bx.min[k] - o[k]) / d[k], tb = (bx.max[k] - o[k]) / d[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        hit = t0 <= t1;
      }
      if (hit && t0 > 0 && t0 < best) best = t0;
    }
    return best;
  }
};

/// One sweep of `sensor` from T_world_lidar; rings and per-point times filled. When `velocity`
/// is non-zero the sensor moves during the sweep (world frame, m/s), so deskew matters.
inline Scan simulate_scan(const Scene& scene, const SensorModel& sensor,
                          const Eigen::Isometry3d& T_world_lidar, double stamp_s,
                          double noise_m = 0.0, unsigned seed = 1,
                          const Eigen::Vector3d& velocity_world = Eigen::Vector3d::Zero()) {
  Scan scan;
  scan.stamp_s = stamp_s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m > 0 ? noise_m : 1e-12);
  const auto beams = static_cast<int>(sensor.beam_altitudes_rad.size());
  for (int c = 0; c < sensor.columns; ++c) {
    const double az = -M_PI + (c + 0.5) * 2 * M_PI / sensor.columns;
    const double t = sensor.scan_period_s * c / sensor.columns;
    Eigen::Isometry3d T = T_world_lidar;
    T.translation() += velocity_world * t;
    for (int b = 0; b < beams; ++b) {
      const double el = sensor.beam_altitudes_rad[static_cast<size_t>(b)];
      const Eigen::Vector3d d_l(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
      const double r = scene.cast(T.translation(), T.linear() * d_l);
      if (!std::isfinite(r) || r > sensor.max_range_m || r < sensor.min_range_m) continue;
      const double rn = noise_m > 0 ? r + noise(rng) : r;
      scan.points_lidar.push_back((d_l * rn).cast<float>());  // in the sensor frame at time t
      scan.ring.push_back(static_cast<std::uint16_t>(b));
      scan.time_s.push_back(static_cast<float>(t));
      scan.intensity.push_back(1.f);
    }
  }
  return scan;
}

/// A vineyard block: `rows` rows of posts (every `post_spacing_m`) with trunks between them,
/// rows `row_spacing_m` apart along y, running along x from 0 to `length_m`; plus a few
/// buildings around so the long rows are not the only structure.
inline Scene vineyard_scene(int rows = 6, double length_m = 60.0, double row_spacing_m = 3.0,
                            double post_spacing_m = 6.0, unsigned seed = 3) {
  Scene s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), rad(0.04, 0.09);
  for (int r = 0; r < rows; ++r) {
    const double y = r * row_spacing_m;
    for (double x = 0; x <= length_m + 1e-6; x += post_spacing_m)
      s.cylinders.push_back({x, y, 0.05, 0.0, 2.0});  // posts
    for (double x = 1.0; x < length_m; x += 1.2)
      s.cylinders.push_back({x + jitter(rng), y + 0.05 * jitter(rng), rad(rng), 0.0,
                             1.2 + jitter(rng)});  // trunks
    // Canopy: a thin box along the row (the trellis wire and foliage band).
    s.boxes.push_back({Eigen::Vector3d(0, y - 0.25, 1.3), Eigen::Vector3d(length_m, y + 0.25, 1.8)});
  }
  s.boxes.push_back({Eigen::Vector3d(-12, -10, 0), Eigen::Vector3d(-8, -2, 4)});
  s.boxes.push_back({Eigen::Vector3d(length_m + 8, 4, 0), Eigen::Vector3d(length_m + 14, 12, 3)});
  s.boxes.push_back({Eigen::Vector3d(20, -14, 0), Eigen::Vector3d(30, -11, 3.5)});
  return s;
}

}  // namespace orchard::mapping::testing
