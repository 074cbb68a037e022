#include "tools/vineyard/gnss.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include "common/angles.hpp"

namespace orchard::vineyard {

std::vector<GnssFix> simulate_gnss(const Trajectory& trajectory, const common::LocalEnu& enu,
                                   const GnssConfig& c) {
  if (!(c.rate_hz > 0 && c.correlation_time_s > 0 && c.sigma_horizontal_m >= 0 &&
        c.sigma_up_m >= 0 && c.heading_sigma_deg >= 0)) {
    throw std::invalid_argument("gnss: rate_hz, correlation_time_s > 0 and sigmas >= 0");
  }
  std::mt19937_64 rng(c.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double dt = 1.0 / c.rate_hz;
  const double phi = std::exp(-dt / c.correlation_time_s);
  const double drive = std::sqrt(1.0 - phi * phi);  // keeps the stationary sigma
  const Eigen::Vector3d sigma(c.sigma_horizontal_m, c.sigma_horizontal_m, c.sigma_up_m);
  Eigen::Vector3d err(unit(rng), unit(rng), unit(rng));
  err = err.cwiseProduct(sigma);
  std::vector<GnssFix> out;
  const int n = static_cast<int>(std::floor(trajectory.duration_s() * c.rate_hz + 1e-9)) + 1;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    if (i > 0) {
      const Eigen::Vector3d w(unit(rng), unit(rng), unit(rng));
      err = phi * err + drive * w.cwiseProduct(sigma);
    }
    const TrajectorySample s = trajectory.at(t);
    const Eigen::Isometry3d T = trajectory.T_map_base(t);
    GnssFix f;
    f.t_s = t;
    f.p_true_map_m = T * c.primary_antenna_m;
    f.p_map_m = f.p_true_map_m + err;
    f.geodetic = enu.to_geodetic(f.p_map_m);
    const Eigen::Vector3d baseline = T.linear() * (c.secondary_antenna_m - c.primary_antenna_m);
    const double yaw = std::atan2(baseline.y(), baseline.x()) +
                       common::deg_to_rad(c.heading_sigma_deg) * unit(rng);
    f.yaw_enu_rad = common::wrap_angle(yaw);
    f.heading_true_deg = common::enu_yaw_to_heading_deg(f.yaw_enu_rad);
    f.speed_mps = std::abs(s.v_mps);
    f.course_true_deg = common::enu_yaw_to_heading_deg(s.yaw_rad);
    f.std_east_m = c.sigma_horizontal_m;
    f.std_north_m = c.sigma_horizontal_m;
    f.std_up_m = c.sigma_up_m;
    out.push_back(f);
  }
  return out;
}

}  // namespace orchard::vineyard
