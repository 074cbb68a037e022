#include "firmware_host/core/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>

namespace orchard::firmware {

Eigen::Vector2d point_at_extended(const common::Path& path, double s_m) {
  const double length = path.length_m();
  if (s_m <= length) {
    const common::PathSample p = path.at(s_m);
    return {p.x_m, p.y_m};
  }
  const common::PathSample& last = path[path.size() - 1];
  const double beyond = s_m - length;
  return {last.x_m + beyond * std::cos(last.yaw_rad), last.y_m + beyond * std::sin(last.yaw_rad)};
}

double yaw_at_extended(const common::Path& path, double s_m) {
  if (s_m <= path.length_m()) return path.at(s_m).yaw_rad;
  return path[path.size() - 1].yaw_rad;
}

void PurePursuit::update_integral(const common::PathProjection& projection, double dt_s) {
  // Reset when the segment kind changes (row -> turn); conditional (only inside the band) and
  // clamped, against wind-up.
  if (projection.kind != last_kind_) {
    integral_m_s_ = 0.0;
    last_kind_ = projection.kind;
  }
  const double e = projection.lateral_error_m;
  // Crossing the path empties the integral (what it held was built on the other side and
  // would only push the robot further past): with the literal law this bounds the weave.
  if (config_.integral_reset_on_crossing && e * integral_m_s_ < 0.0) integral_m_s_ = 0.0;
  // Leaky integral, exact for constant e over the step: I' = e - leak I.
  if (config_.integral_leak_per_s > 0.0) {
    const double decay = std::exp(-config_.integral_leak_per_s * dt_s);
    integral_m_s_ *= decay;
    if (std::abs(e) < config_.integral_band_m) {
      integral_m_s_ += e * (1.0 - decay) / config_.integral_leak_per_s;
    }
  } else if (std::abs(e) < config_.integral_band_m) {
    integral_m_s_ += e * dt_s;
  }
  integral_m_s_ = std::clamp(integral_m_s_, -config_.integral_limit_m_s, config_.integral_limit_m_s);
}

void PurePursuit::reset(double s_hint_m) {
  progress_.reset(s_hint_m);
  integral_m_s_ = 0.0;
}

double PurePursuit::lookahead_for(double v_mps) const {
  return std::clamp(config_.lookahead_base_m + config_.lookahead_gain_s * std::abs(v_mps),
                    config_.lookahead_min_m, config_.lookahead_max_m);
}

double PurePursuit::regulate_lookahead(const common::Path& path, double s_m, double ld_m) const {
  if (config_.lookahead_curvature_ratio <= 0.0) return ld_m;
  double kappa = 0.0;
  const std::size_t last = path.index_at(s_m + ld_m) + 1;
  for (std::size_t i = path.index_at(s_m); i <= last && i < path.size(); ++i) {
    kappa = std::max(kappa, std::abs(path[i].curvature_radpm));
  }
  if (kappa < 1e-9) return ld_m;
  return std::clamp(config_.lookahead_curvature_ratio / kappa, config_.lookahead_min_m, ld_m);
}

PurePursuitResult PurePursuit::step(const common::Path& path, const common::Se2& T_map_base,
                                    double v_mps, double dt_s) {
  PurePursuitResult r;
  const Eigen::Vector2d p = T_map_base.translation();
  r.projection = progress_.project(path, p, config_.projection_back_m, config_.projection_ahead_m);
  r.remaining_m = std::max(0.0, path.length_m() - r.projection.s_m);

  update_integral(r.projection, dt_s);
  r.integral_m_s = integral_m_s_;
  const double correction = config_.integral_gain * integral_m_s_;
  if (config_.integral_on_lookahead) {
    r.lookahead_offset_m = correction;
  } else {
    r.omega_correction_radps = -correction;
  }

  r.lookahead_m = regulate_lookahead(path, r.projection.s_m, lookahead_for(v_mps));
  r.lookahead_point_m = point_at_extended(path, r.projection.s_m + r.lookahead_m);
  if (r.lookahead_offset_m != 0.0) {
    // Shift the goal to the right of the path (left negative) by Ki * I: with e > 0 (robot on
    // the left) the robot steers harder back, like the omega term but scaled by the geometry.
    const double yaw = yaw_at_extended(path, r.projection.s_m + r.lookahead_m);
    r.lookahead_point_m -= r.lookahead_offset_m * Eigen::Vector2d(-std::sin(yaw), std::cos(yaw));
  }
  const Eigen::Vector2d d = r.lookahead_point_m - p;
  const double c = std::cos(T_map_base.yaw_rad), s = std::sin(T_map_base.yaw_rad);
  const double x_base = c * d.x() + s * d.y();
  const double y_base = -s * d.x() + c * d.y();
  const double chord = std::hypot(x_base, y_base);
  r.alpha_rad = std::atan2(y_base, x_base);
  // The circle through the base origin, tangent to its heading, through the look-ahead point.
  r.curvature_radpm = chord > 1e-6 ? 2.0 * std::sin(r.alpha_rad) / chord : 0.0;
  return r;
}

}  // namespace orchard::firmware
