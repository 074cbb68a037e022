// The ground-motion half of the identification: slip from track motion against ground
// motion, GNSS noise, and identify_plant() which puts the parts together.
#include <algorithm>
#include <cmath>

#include "common/angles.hpp"
#include "tools/replay/identify.hpp"
#include "tools/replay/nelder_mead.hpp"
#include "tools/replay/signal.hpp"

namespace orchard::replay {
namespace {

/// Ground motion in the base frame at its sample times.
struct GroundMotion {
  std::vector<double> t, vx, vy, omega;
  std::string source;
};

std::vector<double> unwrap(const std::vector<double>& yaw) {
  std::vector<double> out(yaw.size());
  for (std::size_t i = 0; i < yaw.size(); ++i) {
    out[i] = i == 0 ? yaw[0] : out[i - 1] + common::wrap_angle(yaw[i] - yaw[i - 1]);
  }
  return out;
}

GroundMotion from_positions(const std::vector<double>& t, const std::vector<double>& x,
                            const std::vector<double>& y, const std::vector<double>& yaw,
                            double half_window) {
  GroundMotion g;
  const Series sx = derivative(make_series(t, x), half_window);
  const Series sy = derivative(make_series(t, y), half_window);
  const Series yaw_s = make_series(t, unwrap(yaw));
  const Series sw = derivative(yaw_s, half_window);
  for (std::size_t i = 0; i < sx.size() && i < sy.size() && i < sw.size(); ++i) {
    const double c = std::cos(yaw_s.value[i]), s = std::sin(yaw_s.value[i]);
    g.t.push_back(sx.t_s[i]);
    g.vx.push_back(c * sx.value[i] + s * sy.value[i]);
    g.vy.push_back(-s * sx.value[i] + c * sy.value[i]);
    g.omega.push_back(sw.value[i]);
  }
  return g;
}

GroundMotion ground_motion(const RunLog& run, double half_window) {
  std::vector<double> t, x, y, yaw;
  GroundMotion g;
  if (run.truth.size() >= 10) {
    for (const auto& p : run.truth) t.push_back(p.t_s), x.push_back(p.x_m), y.push_back(p.y_m),
        yaw.push_back(p.yaw_rad);
    g = from_positions(t, x, y, yaw, half_window);
    // The simulator publishes its true speed and yaw rate: use them over the differences.
    std::vector<double> v_true, w_true;
    for (const auto& p : run.truth) v_true.push_back(p.v_mps), w_true.push_back(p.omega_radps);
    const Series v = make_series(t, v_true), w = make_series(t, w_true);
    for (std::size_t i = 0; i < g.t.size(); ++i) {
      g.vx[i] = interpolate(v, g.t[i]);
      g.omega[i] = interpolate(w, g.t[i]);
    }
    g.source = "SIM_TRUTH";
    return g;
  }
  for (const auto& f : run.gnss) {
    if (!f.yaw_enu_rad || f.fix_quality == 0) continue;
    t.push_back(f.t_s), x.push_back(f.antenna_map_m.x()), y.push_back(f.antenna_map_m.y());
    yaw.push_back(*f.yaw_enu_rad);
  }
  if (t.size() < 10) return g;
  g = from_positions(t, x, y, yaw, std::max(half_window, 0.25));
  g.source = "GNSS_FIX";
  return g;
}

double r_squared(const std::vector<double>& y, const std::vector<double>& pred) {
  double mean = 0.0, sst = 0.0, sse = 0.0;
  for (double v : y) mean += v / static_cast<double>(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    sst += (y[i] - mean) * (y[i] - mean);
    sse += (y[i] - pred[i]) * (y[i] - pred[i]);
  }
  return sst > 0.0 ? 1.0 - sse / sst : 0.0;
}

double rmse(const std::vector<double>& y, const std::vector<double>& pred) {
  double sse = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) sse += (y[i] - pred[i]) * (y[i] - pred[i]);
  return y.empty() ? 0.0 : std::sqrt(sse / static_cast<double>(y.size()));
}

/// Moving samples of track and ground motion, the track series shifted by `offset`.
struct Paired {
  std::vector<double> v_track, w_track, vx, vy, omega;
};

Paired pair(const GroundMotion& g, const Series& v_track, const Series& w_track, double offset,
            double min_speed) {
  Paired p;
  for (std::size_t i = 0; i < g.t.size(); ++i) {
    const double t = g.t[i] - offset;
    if (t < v_track.t_s.front() || t > v_track.t_s.back()) continue;
    const double vt = interpolate(v_track, t);
    if (std::abs(vt) < min_speed) continue;
    p.v_track.push_back(vt);
    p.w_track.push_back(interpolate(w_track, t));
    p.vx.push_back(g.vx[i]);
    p.vy.push_back(g.vy[i]);
    p.omega.push_back(g.omega[i]);
  }
  return p;
}

double longitudinal_sse(const Paired& p, double& slip) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < p.vx.size(); ++i) {
    num += p.vx[i] * p.v_track[i];
    den += p.v_track[i] * p.v_track[i];
  }
  const double gain = den > 0.0 ? num / den : 1.0;
  slip = 1.0 - gain;
  double sse = 0.0;
  for (std::size_t i = 0; i < p.vx.size(); ++i) sse += std::pow(p.vx[i] - gain * p.v_track[i], 2);
  return sse;
}

}  // namespace

SlipFit fit_slip(const RunLog& run, const IdentifyConfig& c) {
  SlipFit fit;
  if (run.chassis.size() < 10) {
    fit.message = "needs CHASSIS_STATE (track motion) to separate slip from the actuator lag";
    return fit;
  }
  const GroundMotion g = ground_motion(run, c.derivative_half_window_s);
  if (g.t.size() < 10) {
    fit.message = "needs SIM_TRUTH or GNSS_FIX with heading for the ground motion";
    return fit;
  }
  fit.ground_source = g.source;
  std::vector<double> t, v, w;
  for (const auto& s : run.chassis) {
    t.push_back(s.t_s), v.push_back(s.v_mps), w.push_back(s.omega_radps);
  }
  const Series v_track = make_series(t, v), w_track = make_series(t, w);
  // Align the two clocks' paths through the system by the best longitudinal fit.
  double best_sse = 1e300, slip = 0.0;
  for (double o = -c.max_align_offset_s; o <= c.max_align_offset_s + 1e-9; o += 0.002) {
    const Paired p = pair(g, v_track, w_track, o, c.min_speed_mps);
    if (p.vx.size() < 10) continue;
    const double sse = longitudinal_sse(p, slip) / static_cast<double>(p.vx.size());
    if (sse < best_sse) best_sse = sse, fit.time_offset_s = o;
  }
  const Paired p = pair(g, v_track, w_track, fit.time_offset_s, c.min_speed_mps);
  if (p.vx.size() < 10) {
    fit.message = "the robot hardly moved (fewer than 10 samples above " +
                  std::to_string(c.min_speed_mps) + " m/s)";
    return fit;
  }
  longitudinal_sse(p, fit.longitudinal_slip);
  // ICR expansion: omega = w_track / (a0 + a1 |w_track|), output error in omega.
  auto omega_model = [&p](const std::vector<double>& a, std::size_t i) {
    return p.w_track[i] / (a[0] + a[1] * std::abs(p.w_track[i]));
  };
  auto icr_cost = [&](const std::vector<double>& a) {
    double sse = 0.0;
    for (std::size_t i = 0; i < p.omega.size(); ++i) {
      sse += std::pow(p.omega[i] - omega_model(a, i), 2);
    }
    return sse;
  };
  const NelderMeadResult nm =
      nelder_mead(icr_cost, {1.0, 0.1}, {0.1, 0.2}, {0.5, 0.0}, {3.0, 5.0}, {400, 1e-14});
  fit.icr_expansion_base = nm.x[0];
  fit.icr_expansion_per_radps = nm.x[1];
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < p.vy.size(); ++i) {
    const double r = p.vx[i] * p.omega[i];
    num += -p.vy[i] * r, den += r * r;
  }
  fit.sideslip_gain_s = den > 0.0 ? num / den : 0.0;
  std::vector<double> pred_v, pred_w;
  for (std::size_t i = 0; i < p.vx.size(); ++i) {
    pred_v.push_back((1.0 - fit.longitudinal_slip) * p.v_track[i]);
    pred_w.push_back(omega_model(nm.x, i));
  }
  fit.rmse_v_mps = rmse(p.vx, pred_v), fit.r2_v = r_squared(p.vx, pred_v);
  fit.rmse_omega_radps = rmse(p.omega, pred_w), fit.r2_omega = r_squared(p.omega, pred_w);
  fit.samples = p.vx.size();
  fit.ok = true;
  return fit;
}

}  // namespace orchard::replay
