#include "tools/replay/infer_gains.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

namespace orchard::replay {
namespace {

/// Least squares y = X b; nullopt when X is rank deficient or too short.
std::optional<Eigen::VectorXd> solve(const std::vector<std::vector<double>>& rows,
                                     const std::vector<double>& y, double min_spread) {
  if (rows.size() < 10) return std::nullopt;
  const auto n = static_cast<Eigen::Index>(rows.size());
  const auto k = static_cast<Eigen::Index>(rows.front().size());
  Eigen::MatrixXd x(n, k);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::vector<double>& row = rows[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < k; ++j) x(i, j) = row[static_cast<std::size_t>(j)];
    b(i) = y[static_cast<std::size_t>(i)];
  }
  const Eigen::VectorXd last = x.col(k - 1);
  if (last.maxCoeff() - last.minCoeff() < min_spread) return std::nullopt;
  return Eigen::VectorXd(x.colPivHouseholderQr().solve(b));
}

}  // namespace

InferredGains infer_gains(const RunLog& run, const GainSet& defaults) {
  InferredGains out;
  out.gains = defaults;
  const auto& tr = run.tracking;
  double ld_min = 1e9, ld_max = -1e9, w_max = 0.0;
  for (const auto& t : tr) {
    ld_min = std::min(ld_min, t.lookahead_m);
    ld_max = std::max(ld_max, t.lookahead_m);
    w_max = std::max(w_max, std::abs(t.omega_cmd_radps));
  }
  std::vector<std::vector<double>> ld_rows, ki_rows;
  std::vector<double> ld_y, ki_y;
  for (std::size_t i = 1; i < tr.size(); ++i) {
    // Ld uses the previous cycle's speed command; skip cycles at the clamps.
    const bool next_cycle = tr[i].cycle == tr[i - 1].cycle + 1;
    const double ld = tr[i].lookahead_m;
    if (next_cycle && ld > ld_min + 1e-6 && ld < ld_max - 1e-6) {
      ld_rows.push_back({1.0, std::abs(tr[i - 1].v_cmd_mps)});
      ld_y.push_back(ld);
    }
    // omega = v kappa - Ki * integral, unless the yaw-rate limit clipped it.
    const TrackingSample& t = tr[i];
    if (std::abs(t.omega_cmd_radps) < 0.95 * w_max && std::abs(t.integral_m_s) > 1e-4) {
      ki_rows.push_back({-t.integral_m_s});
      ki_y.push_back(t.omega_cmd_radps - t.v_cmd_mps * t.curvature_cmd_radpm);
    }
  }
  // Cycles whose Ld the curvature regulation shortened lie below the line Ld0 + Kv |v|:
  // drop what lies below the current fit and refit until nothing changes (upper envelope).
  for (int iter = 0; iter < 20; ++iter) {
    const auto x = solve(ld_rows, ld_y, 0.1);
    if (!x) break;
    out.gains.lookahead_base_m = (*x)(0);
    out.gains.lookahead_gain_s = (*x)(1);
    out.lookahead_ok = true;
    std::vector<std::vector<double>> keep_rows;
    std::vector<double> keep_y;
    for (std::size_t i = 0; i < ld_rows.size(); ++i) {
      const double fit = (*x)(0) + (*x)(1) * ld_rows[i][1];
      if (ld_y[i] >= fit - 1e-4) keep_rows.push_back(ld_rows[i]), keep_y.push_back(ld_y[i]);
    }
    if (keep_rows.size() == ld_rows.size()) break;
    ld_rows = std::move(keep_rows);
    ld_y = std::move(keep_y);
  }
  if (const auto x = solve(ki_rows, ki_y, 1e-3)) {
    out.gains.integral_gain = std::max(0.0, (*x)(0));
    out.integral_ok = true;
  }
  out.message = std::string(out.lookahead_ok ? "Ld0, Kv from TRACKING.lookahead_m"
                                             : "Ld0, Kv from the configuration") +
                "; " +
                (out.integral_ok ? "Ki from TRACKING.integral_m_s" : "Ki from the configuration");
  return out;
}

}  // namespace orchard::replay
