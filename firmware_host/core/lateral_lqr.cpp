#include "firmware_host/core/lateral_lqr.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/angles.hpp"

namespace orchard::firmware {
namespace {

using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;
using Mat5 = Eigen::Matrix<double, 5, 5>;

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("lateral_lqr.") + field + " " + what);
}

// exp(M) by scaling and squaring of a Taylor series (M is small: period x 1/lag).
Mat5 expm(const Mat5& M) {
  int squarings = 0;
  double norm = M.cwiseAbs().rowwise().sum().maxCoeff();
  Mat5 A = M;
  while (norm > 0.25) {
    A *= 0.5;
    norm *= 0.5;
    ++squarings;
  }
  Mat5 result = Mat5::Identity(), term = Mat5::Identity();
  for (int k = 1; k <= 12; ++k) {
    term = term * A / static_cast<double>(k);
    result += term;
  }
  for (int i = 0; i < squarings; ++i) result = result * result;
  return result;
}

}  // namespace

void validate(const LateralLqrConfig& c) {
  require(std::isfinite(c.period_s) && c.period_s > 0.0 && c.period_s <= 0.2, "period_s",
          "must be in (0, 0.2] s");
  require(std::isfinite(c.actuator_lag_s) && c.actuator_lag_s >= 0.0, "actuator_lag_s",
          "must not be negative");
  require(std::isfinite(c.actuator_delay_s) && c.actuator_delay_s >= 0.0, "actuator_delay_s",
          "must not be negative");
  require(c.actuator_lag_s + c.actuator_delay_s > 1e-3, "actuator_lag_s + actuator_delay_s",
          "must be at least 1 ms");
  require(std::isfinite(c.weight_integral) && c.weight_integral >= 0.0, "weight_integral",
          "must not be negative");
  require(std::isfinite(c.weight_lateral) && c.weight_lateral > 0.0, "weight_lateral",
          "must be positive");
  require(std::isfinite(c.weight_heading) && c.weight_heading >= 0.0, "weight_heading",
          "must not be negative");
  require(std::isfinite(c.weight_omega) && c.weight_omega > 0.0, "weight_omega",
          "must be positive");
  require(c.schedule_min_speed_mps > 0.0 && c.schedule_max_speed_mps > c.schedule_min_speed_mps,
          "schedule_min_speed_mps/schedule_max_speed_mps", "must satisfy 0 < min < max");
  require(c.integral_limit_m_s >= 0.0 && c.integral_band_m >= 0.0, "integral_*",
          "must not be negative");
  require(c.max_correction_radps > 0.0, "max_correction_radps", "must be positive");
}

LqrGain solve_lateral_lqr(const LateralLqrConfig& c, double v) {
  const double tau = c.actuator_lag_s + c.actuator_delay_s;
  Mat5 M = Mat5::Zero();  // [A B; 0 0] * T, zero-order hold
  M(0, 1) = 1.0;
  M(1, 2) = v;
  M(2, 3) = 1.0;
  M(3, 3) = -1.0 / tau;
  M(3, 4) = 1.0 / tau;
  const Mat5 E = expm(M * c.period_s);
  const Mat4 A = E.topLeftCorner<4, 4>();
  const Vec4 B = E.topRightCorner<4, 1>();
  const Vec4 q{c.weight_integral, c.weight_lateral, c.weight_heading, 0.0};
  const Mat4 Q = q.asDiagonal();
  const double R = c.weight_omega;
  Mat4 P = Q;
  for (int it = 0; it < 20000; ++it) {
    const double s = R + B.dot(P * B);
    const Eigen::RowVector4d K = (B.transpose() * P * A) / s;
    const Mat4 next = Q + A.transpose() * P * A - A.transpose() * P * B * K;
    const double change = (next - P).cwiseAbs().maxCoeff();
    P = 0.5 * (next + next.transpose());
    if (change <= 1e-10 * std::max(1.0, P.cwiseAbs().maxCoeff())) {
      const Eigen::RowVector4d k = (B.transpose() * P * A) / (R + B.dot(P * B));
      return {k[0], k[1], k[2], k[3]};
    }
  }
  throw std::runtime_error("lateral LQR: the Riccati iteration did not converge at v = " +
                           std::to_string(v) + " m/s");
}

LateralLqr::LateralLqr(const LateralLqrConfig& config) : config_(config) {
  validate(config_);
  for (int i = 0; i < kSchedule; ++i) {
    const double f = static_cast<double>(i) / (kSchedule - 1);
    const double v = config_.schedule_min_speed_mps +
                     f * (config_.schedule_max_speed_mps - config_.schedule_min_speed_mps);
    table_[static_cast<std::size_t>(i)] = solve_lateral_lqr(config_, v);
  }
}

void LateralLqr::reset(double s_hint_m) {
  progress_.reset(s_hint_m);
  integral_m_s_ = 0.0;
}

LqrGain LateralLqr::gain_for(double v_mps) const {
  const double lo = config_.schedule_min_speed_mps, hi = config_.schedule_max_speed_mps;
  const double f = (std::clamp(std::abs(v_mps), lo, hi) - lo) / (hi - lo) * (kSchedule - 1);
  const int i = std::min(static_cast<int>(f), kSchedule - 2);
  const double w = f - i;
  const LqrGain& a = table_[static_cast<std::size_t>(i)];
  const LqrGain& b = table_[static_cast<std::size_t>(i + 1)];
  return {a.k_integral + w * (b.k_integral - a.k_integral),
          a.k_lateral + w * (b.k_lateral - a.k_lateral),
          a.k_heading + w * (b.k_heading - a.k_heading), a.k_omega + w * (b.k_omega - a.k_omega)};
}

PurePursuitResult LateralLqr::step(const common::Path& path, const common::Se2& T_map_base,
                                   double v_mps, double omega_radps, double dt_s) {
  PurePursuitResult r;
  const Eigen::Vector2d p = T_map_base.translation();
  r.projection = progress_.project(path, p, config_.projection_back_m, config_.projection_ahead_m);
  r.remaining_m = std::max(0.0, path.length_m() - r.projection.s_m);
  if (r.projection.kind != last_kind_) {  // a new segment: its bias is another one
    integral_m_s_ = 0.0;
    last_kind_ = r.projection.kind;
  }
  const double e = r.projection.lateral_error_m;
  if (std::abs(e) < config_.integral_band_m) integral_m_s_ += e * dt_s;
  integral_m_s_ = std::clamp(integral_m_s_, -config_.integral_limit_m_s, config_.integral_limit_m_s);

  // Feed-forward: the path curvature where the robot will be once the command acts.
  const double s_ff = r.projection.s_m + std::abs(v_mps) * config_.curvature_preview_s;
  const double kappa = s_ff <= path.length_m() ? path.at(s_ff).curvature_radpm : 0.0;
  const double psi = r.projection.heading_error_rad(T_map_base.yaw_rad);
  const double dw = omega_radps - v_mps * r.projection.curvature_radpm;
  const LqrGain k = gain_for(v_mps);
  const double u = -(k.k_integral * integral_m_s_ + k.k_lateral * e + k.k_heading * psi +
                     k.k_omega * dw);
  r.integral_m_s = integral_m_s_;
  r.curvature_radpm = kappa;
  r.omega_correction_radps =
      std::clamp(u, -config_.max_correction_radps, config_.max_correction_radps);
  r.lookahead_m = s_ff - r.projection.s_m;
  const common::PathSample ahead = path.at(std::min(s_ff, path.length_m()));
  r.lookahead_point_m = {ahead.x_m, ahead.y_m};
  return r;
}

}  // namespace orchard::firmware
