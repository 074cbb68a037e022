#include "firmware_host/core/state_estimator.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "common/angles.hpp"

namespace orchard::firmware {
namespace {

// State indices.
constexpr int kX = 0, kY = 1, kYaw = 2, kKv = 3, kA0 = 4, kA1 = 5, kKs = 6, kBx = 7, kBy = 8;
// Consecutive rejected positions after which the filter starts again from the measurements
// (a pose that left the truth for good must not lock itself out).
constexpr int kMaxConsecutiveRejects = 20;

bool finite(double a) { return std::isfinite(a); }

}  // namespace

StateEstimator::StateEstimator(const StateEstimatorConfig& config, const AntennaConfig& antenna)
    : config_(config), antenna_(antenna) {}

void StateEstimator::reset() {
  valid_ = false;
  have_init_position_ = have_init_heading_ = false;
  count_ = head_ = 0;
  last_position_epoch_ns_ = last_heading_epoch_ns_ = 0;
  consecutive_rejects_ = 0;
}

void StateEstimator::propagate(Vec& x, Mat& P, const MotionInput& u, double dt) const {
  if (!(dt > 0.0)) return;
  // ICR kinematics of a tracked vehicle: the tracks' yaw rate w_t is slowed by the expansion
  // factor alpha = a0 + a1 |w_t|, the speed scaled by kv, and the body slides outwards,
  // v_y = -ks v w.
  const double wt = u.omega_radps;
  const double alpha = std::max(0.5, x[kA0] + x[kA1] * std::abs(wt));
  const double v = x[kKv] * u.v_mps, w = wt / alpha, vy = -x[kKs] * v * w;
  const double ym = x[kYaw] + 0.5 * w * dt;
  const double c = std::cos(ym), s = std::sin(ym);
  x[kX] += (v * c - vy * s) * dt;
  x[kY] += (v * s + vy * c) * dt;
  x[kYaw] = common::wrap_angle(x[kYaw] + w * dt);
  const double a = std::exp(-dt / config_.rtk_correlation_s);
  x[kBx] *= a;
  x[kBy] *= a;

  // Jacobian. Through w (the midpoint yaw and the sideslip), then w through a0, a1.
  const double dvy_dw = -x[kKs] * v;
  const double dx_dw = (-v * s - vy * c) * 0.5 * dt * dt - s * dvy_dw * dt;
  const double dy_dw = (v * c - vy * s) * 0.5 * dt * dt + c * dvy_dw * dt;
  const double dw_da0 = -wt / (alpha * alpha), dw_da1 = dw_da0 * std::abs(wt);
  const double dvy_dkv = -x[kKs] * u.v_mps * w, dvy_dks = -v * w;
  Mat F = Mat::Identity();
  F(kX, kYaw) = (-v * s - vy * c) * dt;
  F(kY, kYaw) = (v * c - vy * s) * dt;
  F(kX, kKv) = (u.v_mps * c - dvy_dkv * s) * dt;
  F(kY, kKv) = (u.v_mps * s + dvy_dkv * c) * dt;
  F(kX, kKs) = -s * dvy_dks * dt;
  F(kY, kKs) = c * dvy_dks * dt;
  F(kX, kA0) = dx_dw * dw_da0;
  F(kY, kA0) = dy_dw * dw_da0;
  F(kYaw, kA0) = dt * dw_da0;
  F(kX, kA1) = dx_dw * dw_da1;
  F(kY, kA1) = dy_dw * dw_da1;
  F(kYaw, kA1) = dt * dw_da1;
  F(kBx, kBx) = F(kBy, kBy) = a;

  // Process noise: along / across the track per metre driven, rotated into the map.
  const double dist = std::abs(v) * dt;
  double q_lon = config_.longitudinal_noise_m2pm * dist;
  double q_yaw = config_.yaw_noise_rad2pm * dist + config_.yaw_noise_still_rad2ps * dt;
  if (!u.odometry) {
    q_lon += config_.command_noise_m2ps * dt;
    q_yaw += config_.command_yaw_noise_rad2ps * dt;
  }
  const double q_lat = config_.lateral_noise_m2pm * dist;
  Mat Q = Mat::Zero();
  Q(kX, kX) = c * c * q_lon + s * s * q_lat;
  Q(kY, kY) = s * s * q_lon + c * c * q_lat;
  Q(kX, kY) = Q(kY, kX) = c * s * (q_lon - q_lat);
  Q(kYaw, kYaw) = q_yaw;
  Q(kKv, kKv) = Q(kA0, kA0) = Q(kA1, kA1) = Q(kKs, kKs) = config_.slip_noise_per_s * dt;
  Q(kBx, kBx) = Q(kBy, kBy) = bias_sigma_m_ * bias_sigma_m_ * (1.0 - a * a);
  P = F * P * F.transpose() + Q;
}

void StateEstimator::predict(int64_t now_ns, const MotionInput& input) {
  MotionInput in = input;
  if (!finite(in.v_mps) || !finite(in.omega_radps)) {
    ++counters_.bad_inputs;
    in = MotionInput{0.0, 0.0, false};
  }
  if (!in.odometry) ++counters_.command_predictions;
  if (!have_time_ || now_ns <= t_ns_) {
    if (!have_time_) t_ns_ = now_ns;
    have_time_ = true;
    u_ = in;
    return;
  }
  if (valid_) {
    // The odometry read now is the motion over the interval that ends now.
    const Node n{t_ns_, x_, P_, in};
    if (count_ < kHistory) {
      node(count_) = n;
      ++count_;
    } else {
      history_[static_cast<std::size_t>(head_)] = n;
      head_ = (head_ + 1) % kHistory;
    }
    propagate(x_, P_, in, static_cast<double>(now_ns - t_ns_) * 1e-9);
  }
  t_ns_ = now_ns;
  u_ = in;
}

int64_t StateEstimator::epoch_mono_ns(int64_t receive_ns, int64_t epoch_utime_us) {
  const auto min_latency_ns = static_cast<int64_t>(config_.gnss_min_latency_s * 1e9);
  if (epoch_utime_us <= 0) return receive_ns - min_latency_ns;
  const int64_t candidate = epoch_utime_us * 1000 - receive_ns;
  const bool inconsistent =
      have_clock_offset_ && std::abs(candidate - clock_offset_ns_) > 1'000'000'000;
  clock_jumps_ = inconsistent ? clock_jumps_ + 1 : 0;
  if (!have_clock_offset_ || clock_jumps_ >= 5) {
    // First epoch, or the receiver's clock jumped (five epochs in a row agree on it; one odd
    // time stamp does not move the offset).
    clock_offset_ns_ = candidate;
    have_clock_offset_ = true;
    clock_jumps_ = 0;
  } else if (!inconsistent) {
    // The offset of the least-delayed epoch, allowed to drift by 100 ppm between epochs.
    clock_offset_ns_ -= (receive_ns - clock_offset_seen_ns_) / 10'000;
    clock_offset_ns_ = std::max(clock_offset_ns_, candidate);
  }
  clock_offset_seen_ns_ = receive_ns;
  return epoch_utime_us * 1000 - clock_offset_ns_ - min_latency_ns;
}

int StateEstimator::rewind_to(int64_t t_ns, Vec& x, Mat& P) {
  if (t_ns >= t_ns_) {
    x = x_;
    P = P_;
    return count_;  // "after the newest node": the current state
  }
  for (int k = count_ - 1; k >= 0; --k) {
    const Node& n = node(k);
    if (n.t_ns <= t_ns) {
      x = n.x;
      P = n.P;
      propagate(x, P, n.u, static_cast<double>(t_ns - n.t_ns) * 1e-9);
      return k;
    }
  }
  return -1;
}

std::optional<StateEstimator::Rewound> StateEstimator::rewind_for_update(int64_t t_ns,
                                                                        int64_t last_epoch_ns) {
  Rewound r;
  r.index = t_ns > last_epoch_ns ? rewind_to(t_ns, r.x, r.P) : -1;
  if (r.index < 0) {
    ++counters_.stale_measurements;
    return std::nullopt;
  }
  return r;
}

bool StateEstimator::keep_for_initialisation(int64_t t_ns, int64_t& last_epoch_ns) {
  last_epoch_ns = t_ns;
  if (have_init_position_ && have_init_heading_) initialise(t_ns);
  return true;
}

void StateEstimator::replay_from(int index, int64_t t_ns, const Vec& x, const Mat& P) {
  if (index >= count_) {
    x_ = x;
    P_ = P;
    return;
  }
  Node& first = node(index);
  first.t_ns = t_ns;
  first.x = x;
  first.P = P;
  Vec xc = x;
  Mat Pc = P;
  int64_t tc = t_ns;
  MotionInput uc = first.u;
  for (int k = index + 1; k < count_; ++k) {
    Node& n = node(k);
    propagate(xc, Pc, uc, static_cast<double>(n.t_ns - tc) * 1e-9);
    n.x = xc;
    n.P = Pc;
    tc = n.t_ns;
    uc = n.u;
  }
  propagate(xc, Pc, uc, static_cast<double>(t_ns_ - tc) * 1e-9);
  x_ = xc;
  P_ = Pc;
}

double StateEstimator::rtk_sigma_m(const PositionMeasurement& m) const {
  double sigma = config_.rtk_sigma_other_m;
  if (m.gst_valid && finite(m.std_east_m) && finite(m.std_north_m) && m.std_east_m > 0.0 &&
      m.std_north_m > 0.0) {
    sigma = std::sqrt(0.5 * (m.std_east_m * m.std_east_m + m.std_north_m * m.std_north_m));
  } else if (m.quality == 4) {
    sigma = config_.rtk_sigma_fixed_m;
  } else if (m.quality == 5) {
    sigma = config_.rtk_sigma_float_m;
  }
  return std::max(sigma, config_.rtk_sigma_min_m);
}

void StateEstimator::initialise(int64_t t_ns) {
  const double yaw = init_yaw_rad_;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double sb = config_.rtk_correlated_fraction * init_sigma_m_;
  x_ = Vec::Zero();
  x_[kX] = init_east_m_ - (c * antenna_.primary_x_m - s * antenna_.primary_y_m);
  x_[kY] = init_north_m_ - (s * antenna_.primary_x_m + c * antenna_.primary_y_m);
  x_[kYaw] = yaw;
  x_[kKv] = 1.0;
  x_[kA0] = config_.icr_expansion_prior;
  P_ = Mat::Zero();
  const double lever = std::hypot(antenna_.primary_x_m, antenna_.primary_y_m);
  const double hs2 = config_.heading_sigma_rad * config_.heading_sigma_rad;
  P_(kX, kX) = P_(kY, kY) = init_sigma_m_ * init_sigma_m_ + lever * lever * hs2;
  P_(kYaw, kYaw) = hs2;
  const auto sq = [](double a) { return a * a; };
  P_(kKv, kKv) = sq(config_.speed_ratio_initial_sigma);
  P_(kA0, kA0) = sq(config_.icr_expansion_initial_sigma);
  P_(kA1, kA1) = sq(config_.icr_growth_initial_sigma_s);
  P_(kKs, kKs) = sq(config_.sideslip_initial_sigma_s);
  // p = z - R l - b: the position error is minus the bias plus the white part.
  P_(kBx, kBx) = P_(kBy, kBy) = sb * sb;
  P_(kX, kBx) = P_(kBx, kX) = P_(kY, kBy) = P_(kBy, kY) = -sb * sb;
  bias_sigma_m_ = sb;
  // The fix is of its epoch: carry it to now with the motion in effect.
  if (t_ns < t_ns_) propagate(x_, P_, u_, static_cast<double>(t_ns_ - t_ns) * 1e-9);
  t_ns_ = std::max(t_ns_, t_ns);
  count_ = head_ = 0;
  valid_ = true;
  consecutive_rejects_ = consecutive_heading_rejects_ = 0;
}

void StateEstimator::set_rtk_sigma(Vec& x, Mat& P, double sigma_total_m) {
  const double sb = config_.rtk_correlated_fraction * sigma_total_m;
  if (sb > bias_sigma_m_) {
    // Worse corrections (float): the correlated error may now be this large.
    const double add = sb * sb - bias_sigma_m_ * bias_sigma_m_;
    P(kBx, kBx) += add;
    P(kBy, kBy) += add;
  } else if (sb < 0.5 * bias_sigma_m_) {
    // Back to fixed: a new, small error, independent of the old one.
    x[kBx] = x[kBy] = 0.0;
    for (int i : {kBx, kBy}) {
      P.row(i).setZero();
      P.col(i).setZero();
      P(i, i) = sb * sb;
    }
  }
  bias_sigma_m_ = sb;
}

bool StateEstimator::update_position(const PositionMeasurement& m) {
  if (!finite(m.east_m) || !finite(m.north_m)) {
    ++counters_.bad_inputs;
    return false;
  }
  const double sigma = rtk_sigma_m(m);
  const int64_t t = epoch_mono_ns(m.receive_time_ns, m.epoch_utime_us);
  last_latency_s_ = static_cast<double>(m.receive_time_ns - t) * 1e-9;
  if (!valid_) {
    have_init_position_ = true;
    init_east_m_ = m.east_m;
    init_north_m_ = m.north_m;
    init_sigma_m_ = sigma;
    return keep_for_initialisation(t, last_position_epoch_ns_);
  }
  std::optional<Rewound> at = rewind_for_update(t, last_position_epoch_ns_);
  if (!at) return false;
  auto& [index, x, P] = *at;
  set_rtk_sigma(x, P, sigma);
  const double c = std::cos(x[kYaw]), s = std::sin(x[kYaw]);
  const double lx = antenna_.primary_x_m, ly = antenna_.primary_y_m;
  Eigen::Matrix<double, 2, kStates> H = Eigen::Matrix<double, 2, kStates>::Zero();
  H(0, kX) = H(1, kY) = H(0, kBx) = H(1, kBy) = 1.0;
  H(0, kYaw) = -s * lx - c * ly;
  H(1, kYaw) = c * lx - s * ly;
  const Eigen::Vector2d h{x[kX] + c * lx - s * ly + x[kBx], x[kY] + s * lx + c * ly + x[kBy]};
  const Eigen::Vector2d y = Eigen::Vector2d{m.east_m, m.north_m} - h;
  const double white2 = sigma * sigma * (1.0 - config_.rtk_correlated_fraction *
                                                   config_.rtk_correlated_fraction);
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * std::max(white2, 1e-8);
  const Eigen::Matrix2d S = H * P * H.transpose() + R;
  const Eigen::Matrix2d S_inv = S.inverse();
  const double nis = y.dot(S_inv * y);
  last_position_epoch_ns_ = t;
  if (config_.position_gate > 0.0 && nis > config_.position_gate) {
    ++counters_.position_rejected;
    if (++consecutive_rejects_ >= kMaxConsecutiveRejects) {
      reset();
      update_position(m);
    }
    return false;
  }
  consecutive_rejects_ = 0;
  const Eigen::Matrix<double, kStates, 2> K = P * H.transpose() * S_inv;
  x += K * y;
  x[kYaw] = common::wrap_angle(x[kYaw]);
  const Mat IKH = Mat::Identity() - K * H;
  P = IKH * P * IKH.transpose() + K * R * K.transpose();  // Joseph form
  replay_from(index, t, x, P);
  ++counters_.position_updates;
  return true;
}

bool StateEstimator::update_heading(const HeadingMeasurement& m) {
  if (!finite(m.heading_true_deg)) {
    ++counters_.bad_inputs;
    return false;
  }
  const double yaw_meas = common::wrap_angle(common::heading_deg_to_enu_yaw(m.heading_true_deg) -
                                             antenna_.heading_offset_rad);
  const int64_t t = epoch_mono_ns(m.receive_time_ns, m.epoch_utime_us);
  if (!valid_) {
    have_init_heading_ = true;
    init_yaw_rad_ = yaw_meas;
    return keep_for_initialisation(t, last_heading_epoch_ns_);
  }
  std::optional<Rewound> at = rewind_for_update(t, last_heading_epoch_ns_);
  if (!at) return false;
  auto& [index, x, P] = *at;
  last_heading_epoch_ns_ = t;
  const double r = config_.heading_sigma_rad * config_.heading_sigma_rad;
  const double y = common::wrap_angle(yaw_meas - x[kYaw]);
  const double S = P(kYaw, kYaw) + r;
  if (config_.heading_gate > 0.0 && y * y / S > config_.heading_gate) {
    ++counters_.heading_rejected;
    if (++consecutive_heading_rejects_ >= kMaxConsecutiveRejects) {
      reset();  // the heading left the truth for good: start again from the measurements
      update_heading(m);
    }
    return false;
  }
  consecutive_heading_rejects_ = 0;
  const Vec K = P.col(kYaw) / S;
  x += K * y;
  x[kYaw] = common::wrap_angle(x[kYaw]);
  Mat IKH = Mat::Identity();
  IKH.col(kYaw) -= K;
  P = IKH * P * IKH.transpose() + K * r * K.transpose();
  replay_from(index, t, x, P);
  ++counters_.heading_updates;
  return true;
}

StateEstimate StateEstimator::estimate() const {
  StateEstimate e;
  e.valid = valid_;
  e.time_ns = t_ns_;
  e.latency_s = last_latency_s_;
  if (!valid_) return e;
  e.T_map_base = {x_[kX], x_[kY], x_[kYaw]};
  e.speed_ratio = x_[kKv];
  e.icr_expansion = x_[kA0];
  e.icr_expansion_per_radps = x_[kA1];
  e.sideslip_gain_s = x_[kKs];
  e.v_mps = x_[kKv] * u_.v_mps;
  e.omega_radps =
      u_.omega_radps / std::max(0.5, x_[kA0] + x_[kA1] * std::abs(u_.omega_radps));
  e.rtk_bias_x_m = x_[kBx];
  e.rtk_bias_y_m = x_[kBy];
  e.cov_pose = P_.topLeftCorner<3, 3>();
  const double a = P_(kX, kX), b = P_(kX, kY), d = P_(kY, kY);
  const double largest = 0.5 * (a + d) + std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  e.position_sigma_m = std::sqrt(std::max(largest, 0.0));
  e.heading_sigma_rad = std::sqrt(std::max(P_(kYaw, kYaw), 0.0));
  return e;
}

}  // namespace orchard::firmware
