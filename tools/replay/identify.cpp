#include "tools/replay/identify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "tools/replay/nelder_mead.hpp"
#include "tools/replay/signal.hpp"

namespace orchard::replay {
namespace {

/// The measurement and the grid the model is simulated on.
struct FitProblem {
  Series u;
  std::vector<double> y_t, y;
  double t0 = 0.0, dt = 0.0;
  std::size_t steps = 0;
  double sst = 0.0;  ///< total sum of squares of the measurement
};

double ramp(double from, double to, double max_change) {
  return from + std::clamp(to - from, -max_change, max_change);
}

/// Model output at the measurement times for (delay, lag, log rate limit).
std::vector<double> simulate(const FitProblem& p, double delay, double lag, double rate) {
  std::vector<double> out(p.steps, 0.0);
  const double decay = lag > 0.0 ? std::exp(-p.dt / lag) : 0.0;
  const double max_change = rate * p.dt;
  std::size_t j = 0;  // index into u: last sample at or before t - delay
  double ramped = 0.0, lagged = 0.0;
  for (std::size_t k = 0; k < p.steps; ++k) {
    const double t = p.t0 + p.dt * static_cast<double>(k) - delay;
    while (j + 1 < p.u.size() && p.u.t_s[j + 1] <= t) ++j;
    const double u = p.u.t_s[j] <= t ? p.u.value[j] : 0.0;
    ramped = ramp(ramped, u, max_change);
    lagged = ramped + (lagged - ramped) * decay;
    out[k] = lagged;
  }
  std::vector<double> at_y(p.y_t.size());
  for (std::size_t i = 0; i < p.y_t.size(); ++i) {
    const double f = (p.y_t[i] - p.t0) / p.dt;
    const auto k = std::min(static_cast<std::size_t>(std::max(f, 0.0)), p.steps - 1);
    const double w = std::clamp(f - static_cast<double>(k), 0.0, 1.0);
    at_y[i] = k + 1 < p.steps ? out[k] + w * (out[k + 1] - out[k]) : out[k];
  }
  return at_y;
}

struct Scored {
  double gain = 1.0, sse = 0.0;
};

Scored score(const std::vector<double>& pred, const std::vector<double>& y) {
  double py = 0.0, pp = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    py += pred[i] * y[i];
    pp += pred[i] * pred[i];
  }
  Scored s;
  s.gain = pp > 1e-12 ? py / pp : 1.0;
  for (std::size_t i = 0; i < y.size(); ++i) s.sse += std::pow(y[i] - s.gain * pred[i], 2);
  return s;
}

double variance_sum(const std::vector<double>& y) {
  double mean = 0.0;
  for (double v : y) mean += v / static_cast<double>(y.size());
  double sst = 0.0;
  for (double v : y) sst += (v - mean) * (v - mean);
  return sst;
}

/// The measurement on the model's grid, or a message saying why there is nothing to fit.
std::optional<FitProblem> make_problem(const std::vector<double>& u_t, const std::vector<double>& u,
                                       const std::vector<double>& y_t, const std::vector<double>& y,
                                       const IdentifyConfig& c, std::string& why) {
  FitProblem p;
  p.u = make_series(u_t, u);
  const Series ys = make_series(y_t, y);
  if (p.u.size() < 10 || ys.size() < 10) {
    why = "too few samples (" + std::to_string(p.u.size()) + " commands, " +
          std::to_string(ys.size()) + " measurements)";
    return std::nullopt;
  }
  p.t0 = p.u.t_s.front();
  p.dt = c.resample_dt_s;
  const double t_end = std::min(p.u.t_s.back(), ys.t_s.back());
  for (std::size_t i = 0; i < ys.size(); ++i) {
    if (ys.t_s[i] < p.t0 + c.max_delay_s || ys.t_s[i] > t_end) continue;
    p.y_t.push_back(ys.t_s[i]);
    p.y.push_back(ys.value[i]);
  }
  p.steps = static_cast<std::size_t>((t_end - p.t0) / p.dt) + 2;
  p.sst = p.y.empty() ? 0.0 : variance_sum(p.y);
  if (p.y.size() < 10 || p.sst < 1e-9 * static_cast<double>(p.y.size())) {
    why = "the measurement never changes: nothing to identify";
    return std::nullopt;
  }
  return p;
}

double sse_of(const FitProblem& p, double delay, double lag, double log_rate) {
  return score(simulate(p, delay, lag, std::exp(log_rate)), p.y).sse;
}

LagFit finish(const FitProblem& p, double delay, double lag, double log_rate) {
  const Scored s = score(simulate(p, delay, lag, std::exp(log_rate)), p.y);
  LagFit fit;
  fit.ok = true;
  fit.delay_s = delay;
  fit.lag_s = lag;
  fit.rate_limit = std::exp(log_rate);
  fit.gain = s.gain;
  fit.samples = p.y.size();
  fit.rmse = std::sqrt(s.sse / static_cast<double>(p.y.size()));
  fit.r2 = 1.0 - s.sse / p.sst;
  return fit;
}

}  // namespace

LagFit fit_first_order_delay(const std::vector<double>& u_t, const std::vector<double>& u,
                             const std::vector<double>& y_t, const std::vector<double>& y,
                             const IdentifyConfig& c) {
  LagFit fit;
  const std::optional<FitProblem> prob = make_problem(u_t, u, y_t, y, c, fit.message);
  if (!prob) return fit;
  const FitProblem& p = *prob;
  // The grid runs on a coarser model step (it only has to find the basin), Nelder-Mead on
  // the fine one.
  FitProblem coarse = p;
  coarse.dt = std::max(p.dt, 0.01);
  coarse.steps = static_cast<std::size_t>(static_cast<double>(p.steps) * p.dt / coarse.dt) + 2;
  const double log_rate_max = std::log(c.max_rate_limit);
  auto cost = [&](const std::vector<double>& x) { return sse_of(p, x[0], x[1], x[2]); };
  auto coarse_cost = [&](const std::vector<double>& x) { return sse_of(coarse, x[0], x[1], x[2]); };
  std::vector<double> best{0.0, 0.1, log_rate_max};
  double best_cost = std::numeric_limits<double>::infinity();
  // Coarse grid over delay x lag x ramp limit, then Nelder-Mead restarted from its own result
  // (a restart escapes a simplex that collapsed early, a known weakness of the method).
  for (int i = 0; i <= 25; ++i) {
    for (double lag : {0.01, 0.03, 0.06, 0.1, 0.15, 0.25, 0.4, 0.7, 1.2}) {
      for (double log_rate : {log_rate_max, std::log(4.0), std::log(1.5), std::log(0.5)}) {
        const std::vector<double> x{c.max_delay_s * i / 25.0, std::min(lag, c.max_lag_s),
                                    std::min(log_rate, log_rate_max)};
        const double e = coarse_cost(x);
        if (e < best_cost) best_cost = e, best = x;
      }
    }
  }
  NelderMeadResult nm;
  nm.x = best;
  for (int restart = 0; restart < 3; ++restart) {
    nm = nelder_mead(cost, nm.x, {c.max_delay_s / 25.0, 0.3 * nm.x[1] + 0.01, 0.5},
                     {0.0, 0.0, std::log(0.05)}, {c.max_delay_s, c.max_lag_s, log_rate_max},
                     {c.max_evaluations, 1e-12});
  }
  return finish(p, nm.x[0], nm.x[1], nm.x[2]);
}

void refit_shared_delay(const std::vector<double>& u_t, const std::vector<double>& v_cmd,
                        const std::vector<double>& w_cmd, const std::vector<double>& y_t,
                        const std::vector<double>& v, const std::vector<double>& w,
                        const IdentifyConfig& c, LagFit& speed, LagFit& yaw_rate) {
  if (!speed.ok || !yaw_rate.ok) return;
  std::string why;
  const auto pv = make_problem(u_t, v_cmd, y_t, v, c, why);
  const auto pw = make_problem(u_t, w_cmd, y_t, w, c, why);
  if (!pv || !pw) return;
  // Each channel's error relative to its own variance, so neither dominates.
  auto cost = [&](const std::vector<double>& x) {
    return sse_of(*pv, x[0], x[1], x[2]) / pv->sst + sse_of(*pw, x[0], x[3], x[4]) / pw->sst;
  };
  const double log_rate_max = std::log(c.max_rate_limit);
  NelderMeadResult nm;
  // Start at the better-determined channel's delay (the larger R^2).
  nm.x = {yaw_rate.r2 >= speed.r2 ? yaw_rate.delay_s : speed.delay_s, speed.lag_s,
          std::log(speed.rate_limit), yaw_rate.lag_s, std::log(yaw_rate.rate_limit)};
  const std::vector<double> lo{0.0, 0.0, std::log(0.05), 0.0, std::log(0.05)};
  const std::vector<double> hi{c.max_delay_s, c.max_lag_s, log_rate_max, c.max_lag_s,
                               log_rate_max};
  for (int restart = 0; restart < 2; ++restart) {
    nm = nelder_mead(cost, nm.x, {0.01, 0.3 * nm.x[1] + 0.01, 0.5, 0.3 * nm.x[3] + 0.01, 0.5}, lo,
                     hi, {c.max_evaluations, 1e-12});
  }
  const std::string sv = speed.message, sw = yaw_rate.message;
  speed = finish(*pv, nm.x[0], nm.x[1], nm.x[2]);
  yaw_rate = finish(*pw, nm.x[0], nm.x[3], nm.x[4]);
  speed.message = sv + " (delay shared with yaw rate)";
  yaw_rate.message = sw + " (delay shared with speed)";
}

sim::VehiclePlantConfig to_plant_config(const PlantIdentification& id,
                                        sim::VehiclePlantConfig base) {
  auto near_bound = [](double rate, double bound) { return rate > 0.95 * bound; };
  if (id.speed.ok) {
    base.speed_lag_s = id.speed.lag_s;
    base.delay_s = id.speed.delay_s;
    if (!near_bound(id.speed.rate_limit, IdentifyConfig{}.max_rate_limit)) {
      base.max_accel_mps2 = id.speed.rate_limit;
    }
  }
  if (id.yaw_rate.ok) {
    base.yaw_rate_lag_s = id.yaw_rate.lag_s;
    base.delay_s = id.yaw_rate.delay_s;  // shared with speed when both were fitted
    if (!near_bound(id.yaw_rate.rate_limit, IdentifyConfig{}.max_rate_limit)) {
      base.max_yaw_accel_radps2 = id.yaw_rate.rate_limit;
    }
  }
  if (id.slip.ok) {
    base.surface.name = "identified";
    base.surface.longitudinal_slip = std::clamp(id.slip.longitudinal_slip, 0.0, 0.9);
    base.surface.icr_expansion_base = std::max(1.0, id.slip.icr_expansion_base);
    base.surface.icr_expansion_per_radps = std::max(0.0, id.slip.icr_expansion_per_radps);
    base.surface.sideslip_gain_s = id.slip.sideslip_gain_s;
  }
  return base;
}

}  // namespace orchard::replay
