#include "tools/sim/rtk_receiver.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/angles.hpp"

namespace orchard::sim {
namespace {

void check_noise(const RtkNoiseConfig& n, const std::string& name) {
  if (!(n.sigma_h_correlated_m >= 0.0 && n.sigma_h_white_m >= 0.0 && n.sigma_v_m >= 0.0 &&
        n.heading_sigma_deg >= 0.0)) {
    throw std::invalid_argument("rtk." + name + ": sigmas must not be negative");
  }
  if (!(n.correlation_s > 0.0)) {
    throw std::invalid_argument("rtk." + name + ".correlation_s must be positive");
  }
}

}  // namespace

void validate(const RtkReceiverConfig& c) {
  if (!(c.rate_hz >= 1.0 && c.rate_hz <= 20.0)) {
    throw std::invalid_argument("rtk.rate_hz must be in [1, 20], got " +
                                std::to_string(c.rate_hz));
  }
  if (!(c.latency_s >= 0.0 && c.latency_s < 1.0)) {
    throw std::invalid_argument("rtk.latency_s must be in [0, 1)");
  }
  if ((c.secondary_antenna_base_m - c.primary_antenna_base_m).head<2>().norm() < 0.1) {
    throw std::invalid_argument("rtk: the antennas must be at least 0.1 m apart");
  }
  check_noise(c.fixed, "fixed");
  check_noise(c.floating, "float");
  if (c.satellites < 0 || c.satellites > 99) {
    throw std::invalid_argument("rtk.satellites must be in [0, 99]");
  }
}

RtkReceiver::RtkReceiver(const RtkReceiverConfig& config, const common::Datum& datum)
    : config_(config), enu_(datum), rng_(config.seed) {
  validate(config_);
  slow_error_m_ = {gauss(), gauss(), gauss()};  // start in the stationary distribution
}

Eigen::Vector3d RtkReceiver::primary_antenna_enu(const common::Se2& pose) const {
  const Eigen::Vector2d p = pose.apply(config_.primary_antenna_base_m.head<2>());
  return {p.x(), p.y(), config_.ground_height_m + config_.primary_antenna_base_m.z()};
}

RtkEpoch RtkReceiver::sample(double t_s, const RtkTruth& truth, FixMode mode) {
  const RtkNoiseConfig& n = (mode == FixMode::kFloat) ? config_.floating : config_.fixed;
  const double dt = last_t_s_ < 0.0 ? 1.0 / config_.rate_hz : std::max(t_s - last_t_s_, 0.0);
  last_t_s_ = t_s;
  const double a = std::exp(-dt / n.correlation_s);
  const double b = std::sqrt(1.0 - a * a);
  for (int i = 0; i < 3; ++i) slow_error_m_[i] = a * slow_error_m_[i] + b * gauss();

  RtkEpoch e;
  e.t_s = t_s;
  e.satellites = config_.satellites;
  e.hdop = config_.hdop;
  e.age_s = config_.age_of_corrections_s;
  if (mode == FixMode::kNone) {
    e.quality = 0;
    e.heading_valid = false;
    return e;
  }
  e.quality = (mode == FixMode::kFixed) ? 4 : 5;
  Eigen::Vector3d error{n.sigma_h_correlated_m * slow_error_m_.x() + n.sigma_h_white_m * gauss(),
                        n.sigma_h_correlated_m * slow_error_m_.y() + n.sigma_h_white_m * gauss(),
                        n.sigma_v_m * (0.7 * slow_error_m_.z() + 0.7 * gauss())};
  e.enu_m = primary_antenna_enu(truth.pose) + error;
  e.position = enu_.to_geodetic(e.enu_m);
  const double sigma_h = std::hypot(n.sigma_h_correlated_m, n.sigma_h_white_m);
  e.std_east_m = e.std_north_m = sigma_h;
  e.std_up_m = n.sigma_v_m;

  // Baseline heading: direction from the primary to the secondary antenna.
  const Eigen::Vector2d base = (config_.secondary_antenna_base_m - config_.primary_antenna_base_m).head<2>();
  const double yaw_baseline = truth.pose.yaw_rad + std::atan2(base.y(), base.x());
  e.heading_deg = common::enu_yaw_to_heading_deg(yaw_baseline + common::deg_to_rad(n.heading_sigma_deg) * gauss());

  // Velocity of the primary antenna: body twist at the lever arm, rotated into the map.
  const Eigen::Vector2d r = config_.primary_antenna_base_m.head<2>();
  const Eigen::Vector2d v_base{truth.v_mps - truth.omega_radps * r.y(),
                               truth.v_lateral_mps + truth.omega_radps * r.x()};
  const double c = std::cos(truth.pose.yaw_rad), s = std::sin(truth.pose.yaw_rad);
  Eigen::Vector2d v_map{c * v_base.x() - s * v_base.y(), s * v_base.x() + c * v_base.y()};
  v_map += Eigen::Vector2d{gauss(), gauss()} * config_.speed_sigma_mps;
  e.speed_mps = v_map.norm();
  e.course_deg = common::enu_yaw_to_heading_deg(std::atan2(v_map.y(), v_map.x()));
  return e;
}

}  // namespace orchard::sim
