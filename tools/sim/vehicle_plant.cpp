#include "tools/sim/vehicle_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/angles.hpp"

namespace orchard::sim {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("vehicle plant: ") + field + " " + what);
}

double step_towards(double from, double to, double max_change) {
  return from + std::clamp(to - from, -max_change, max_change);
}

// Exact discretisation of the first-order lag tau * y' + y = u over dt.
double lag(double y, double u, double tau_s, double dt_s) {
  if (tau_s <= 0.0) return u;
  return u + (y - u) * std::exp(-dt_s / tau_s);
}

}  // namespace

SurfaceConfig surface_preset(const std::string& name) {
  // Grass is SurfaceConfig's defaults; every surface keeps the default roughness_correlation_s.
  const SurfaceConfig presets[] = {
      {.name = "ideal", .icr_expansion_base = 1.0, .icr_expansion_per_radps = 0.0,
       .sideslip_gain_s = 0.0, .longitudinal_slip = 0.0,
       .roughness_yaw_rate_sigma_radps = 0.0, .roughness_lateral_sigma_mps = 0.0},
      {.name = "concrete", .icr_expansion_base = 1.02, .icr_expansion_per_radps = 0.10,
       .sideslip_gain_s = 0.01, .longitudinal_slip = 0.005,
       .roughness_yaw_rate_sigma_radps = 0.003, .roughness_lateral_sigma_mps = 0.001},
      {.name = "grass"},
      {.name = "loose_soil", .icr_expansion_base = 1.15, .icr_expansion_per_radps = 0.60,
       .sideslip_gain_s = 0.05, .longitudinal_slip = 0.04,
       .roughness_yaw_rate_sigma_radps = 0.03, .roughness_lateral_sigma_mps = 0.015},
  };
  for (const SurfaceConfig& s : presets) {
    if (s.name == name) return s;
  }
  throw std::invalid_argument("unknown surface '" + name +
                              "' (expected ideal, concrete, grass or loose_soil)");
}

void validate(const VehiclePlantConfig& c) {
  require(c.track_width_m > 0.0 && std::isfinite(c.track_width_m), "track_width_m",
          "must be positive");
  require(c.max_speed_mps > 0.0, "max_speed_mps", "must be positive");
  require(c.max_yaw_rate_radps > 0.0, "max_yaw_rate_radps", "must be positive");
  require(c.max_accel_mps2 > 0.0, "max_accel_mps2", "must be positive");
  require(c.max_yaw_accel_radps2 > 0.0, "max_yaw_accel_radps2", "must be positive");
  require(c.speed_lag_s >= 0.0, "speed_lag_s", "must not be negative");
  require(c.yaw_rate_lag_s >= 0.0, "yaw_rate_lag_s", "must not be negative");
  require(c.delay_s >= 0.0 && c.delay_s <= 2.0, "delay_s", "must be in [0, 2] s");
  const SurfaceConfig& s = c.surface;
  require(s.icr_expansion_base >= 1.0, "surface.icr_expansion_base", "must be >= 1");
  require(s.icr_expansion_per_radps >= 0.0, "surface.icr_expansion_per_radps",
          "must not be negative");
  require(s.longitudinal_slip >= 0.0 && s.longitudinal_slip < 1.0,
          "surface.longitudinal_slip", "must be in [0, 1)");
  require(s.roughness_yaw_rate_sigma_radps >= 0.0 && s.roughness_lateral_sigma_mps >= 0.0,
          "surface.roughness_*_sigma", "must not be negative");
  require(s.roughness_correlation_s > 0.0, "surface.roughness_correlation_s",
          "must be positive");
}

VehiclePlant::VehiclePlant(const VehiclePlantConfig& config, const common::Se2& start)
    : config_(config), rng_(config.seed) {
  validate(config_);
  state_.pose = start;
}

void VehiclePlant::command(double v_mps, double omega_radps) {
  if (!std::isfinite(v_mps) || !std::isfinite(omega_radps)) v_mps = omega_radps = 0.0;
  // Keep only what the delay line still needs: the newest entry older than the delay.
  queue_.push_back({state_.t_s, v_mps, omega_radps});
  while (queue_.size() > 1 && queue_[1].t_s <= state_.t_s - config_.delay_s) queue_.pop_front();
}

void VehiclePlant::brake() {
  queue_.clear();
  limited_v_mps_ = limited_omega_radps_ = lagged_v_mps_ = lagged_omega_radps_ = 0.0;
  state_.v_mps = state_.v_lateral_mps = state_.omega_radps = 0.0;
  state_.track_left_mps = state_.track_right_mps = 0.0;
  state_.cmd_v_mps = state_.cmd_omega_radps = 0.0;
}

VehiclePlant::Timed VehiclePlant::delayed_command() const {
  Timed active{0.0, 0.0, 0.0};
  for (const Timed& c : queue_) {
    if (c.t_s <= state_.t_s - config_.delay_s + 1e-12) active = c;
  }
  return active;
}

void VehiclePlant::step(double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("VehiclePlant::step: dt must be positive");
  constexpr double kMaxSubstep = 0.002;
  const int n = static_cast<int>(std::ceil(dt_s / kMaxSubstep - 1e-9));
  for (int i = 0; i < n; ++i) substep(dt_s / n);
}

void VehiclePlant::substep(double dt) {
  const VehiclePlantConfig& c = config_;
  const SurfaceConfig& surf = c.surface;
  state_.t_s += dt;
  const Timed cmd = delayed_command();
  // Chassis limits, then the motor controllers' ramp, then the drive-train lag.
  const double v_target = std::clamp(cmd.v_mps, -c.max_speed_mps, c.max_speed_mps);
  const double w_target =
      std::clamp(cmd.omega_radps, -c.max_yaw_rate_radps, c.max_yaw_rate_radps);
  limited_v_mps_ = step_towards(limited_v_mps_, v_target, c.max_accel_mps2 * dt);
  limited_omega_radps_ = step_towards(limited_omega_radps_, w_target, c.max_yaw_accel_radps2 * dt);
  lagged_v_mps_ = lag(lagged_v_mps_, limited_v_mps_, c.speed_lag_s, dt);
  lagged_omega_radps_ = lag(lagged_omega_radps_, limited_omega_radps_, c.yaw_rate_lag_s, dt);
  state_.cmd_v_mps = v_target;
  state_.cmd_omega_radps = w_target;

  // Track speeds as the motor controllers hold them (nominal geometry).
  const double half_b = 0.5 * c.track_width_m;
  state_.track_left_mps = lagged_v_mps_ - lagged_omega_radps_ * half_b;
  state_.track_right_mps = lagged_v_mps_ + lagged_omega_radps_ * half_b;

  // ICR kinematics: the track ICRs lie at +-alpha*B/2, alpha growing with turn rate, so the
  // body turns slower than the tracks imply; the ICR's forward offset makes it slide outwards.
  const double w_tracks = (state_.track_right_mps - state_.track_left_mps) / c.track_width_m;
  const double alpha = surf.icr_expansion_base + surf.icr_expansion_per_radps * std::abs(w_tracks);
  const double v_tracks = 0.5 * (state_.track_left_mps + state_.track_right_mps);
  double vx = v_tracks * (1.0 - surf.longitudinal_slip);
  double omega = w_tracks / alpha;
  double vy = -surf.sideslip_gain_s * vx * omega;

  // Terrain roughness: Gauss-Markov disturbances scaled by speed.
  const double a = std::exp(-dt / surf.roughness_correlation_s);
  const double b = std::sqrt(std::max(0.0, 1.0 - a * a));
  rough_yaw_radps_ = a * rough_yaw_radps_ + b * surf.roughness_yaw_rate_sigma_radps * normal_(rng_);
  rough_lat_mps_ = a * rough_lat_mps_ + b * surf.roughness_lateral_sigma_mps * normal_(rng_);
  omega += rough_yaw_radps_ * std::abs(vx);
  vy += rough_lat_mps_ * std::abs(vx);

  // Integrate the body twist (midpoint yaw; substeps are <= 2 ms).
  const double yaw_mid = state_.pose.yaw_rad + 0.5 * omega * dt;
  const double cy = std::cos(yaw_mid), sy = std::sin(yaw_mid);
  state_.pose.x_m += (vx * cy - vy * sy) * dt;
  state_.pose.y_m += (vx * sy + vy * cy) * dt;
  state_.pose.yaw_rad = common::wrap_angle(state_.pose.yaw_rad + omega * dt);
  state_.v_mps = vx;
  state_.v_lateral_mps = vy;
  state_.omega_radps = omega;
  state_.odom_left_m += state_.track_left_mps * dt;
  state_.odom_right_m += state_.track_right_mps * dt;
}

double VehiclePlant::measured_v_mps() const {
  return 0.5 * (state_.track_left_mps + state_.track_right_mps);
}

double VehiclePlant::measured_omega_radps() const {
  return (state_.track_right_mps - state_.track_left_mps) / config_.track_width_m;
}

}  // namespace orchard::sim
