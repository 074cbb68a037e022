// GNSS noise characteristics of a run and identify_plant(), which assembles the parts.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/angles.hpp"
#include "tools/replay/identify.hpp"
#include "tools/replay/signal.hpp"

namespace orchard::replay {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// Distinct epochs (the controller may republish one fix every cycle).
std::vector<GnssSample> epochs(const RunLog& run) {
  std::vector<GnssSample> out;
  for (const GnssSample& f : run.gnss) {
    if (f.fix_quality == 0) continue;
    if (!out.empty() && f.antenna_map_m == out.back().antenna_map_m) continue;
    out.push_back(f);
  }
  return out;
}

struct TruthSeries {
  Series x, y, c, s;
};

TruthSeries truth_series(const RunLog& run) {
  std::vector<double> t, x, y, c, s;
  for (const auto& p : run.truth) {
    t.push_back(p.t_s), x.push_back(p.x_m), y.push_back(p.y_m);
    c.push_back(std::cos(p.yaw_rad)), s.push_back(std::sin(p.yaw_rad));
  }
  return {make_series(t, x), make_series(t, y), make_series(t, c), make_series(t, s)};
}

/// Residuals of the fixes against the truth `latency` earlier, with the lever arm fitted out:
/// antenna = base + R(yaw) * lever. Returns the per-axis RMS; fills the heading errors.
double residual_rms(const std::vector<GnssSample>& ep, const TruthSeries& tr, double latency,
                    std::vector<double>* heading_err) {
  Eigen::MatrixXd a(2 * ep.size(), 2);
  Eigen::VectorXd b(2 * ep.size());
  for (std::size_t i = 0; i < ep.size(); ++i) {
    const double t = ep[i].t_s - latency;
    const double yc = interpolate(tr.c, t), ys = interpolate(tr.s, t);
    a.row(2 * i) << yc, -ys;
    a.row(2 * i + 1) << ys, yc;
    b(2 * i) = ep[i].antenna_map_m.x() - interpolate(tr.x, t);
    b(2 * i + 1) = ep[i].antenna_map_m.y() - interpolate(tr.y, t);
    if (heading_err != nullptr && ep[i].yaw_enu_rad) {
      heading_err->push_back(common::wrap_angle(*ep[i].yaw_enu_rad - std::atan2(ys, yc)));
    }
  }
  const Eigen::Vector2d lever = a.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd r = b - a * lever;
  return std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
}

void noise_from_truth(const std::vector<GnssSample>& ep, const RunLog& run, GnssNoise& n) {
  const TruthSeries tr = truth_series(run);
  // GNSS_FIX carries the time it was received: find the latency that explains it best.
  double best = 1e300;
  for (double latency = 0.0; latency <= 0.3 + 1e-9; latency += 0.002) {
    const double rms = residual_rms(ep, tr, latency, nullptr);
    if (rms < best) best = rms, n.latency_s = latency;
  }
  std::vector<double> heading_err;
  n.sigma_position_m = residual_rms(ep, tr, n.latency_s, &heading_err);
  if (heading_err.size() > 2) {
    double mean = 0.0, var = 0.0;
    for (double e : heading_err) mean += e / static_cast<double>(heading_err.size());
    for (double e : heading_err) var += (e - mean) * (e - mean);
    n.sigma_heading_rad = std::sqrt(var / static_cast<double>(heading_err.size() - 1));
  }
  n.from_truth = true;
}

/// White noise on a smooth signal: var(x[k+1] - 2 x[k] + x[k-1]) = 6 sigma^2.
double sigma_from_second_differences(const std::vector<double>& x) {
  std::vector<double> d2;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    d2.push_back(std::abs(x[i + 1] - 2 * x[i] + x[i - 1]));
  }
  // Median absolute value of a normal variable is 0.6745 sigma (robust to manoeuvres).
  return median(d2) / 0.6745 / std::sqrt(6.0);
}

void noise_from_receiver(const std::vector<GnssSample>& ep, GnssNoise& n) {
  std::vector<double> gst, yaw, east;
  for (const auto& f : ep) {
    if (f.std_m) gst.push_back(0.5 * (f.std_m->x() + f.std_m->y()));
    if (f.yaw_enu_rad) yaw.push_back(*f.yaw_enu_rad);
    east.push_back(f.antenna_map_m.x());
  }
  n.sigma_position_m =
      gst.size() > ep.size() / 2 ? median(gst) : sigma_from_second_differences(east);
  for (std::size_t i = 1; i < yaw.size(); ++i) {
    yaw[i] = yaw[i - 1] + common::wrap_angle(yaw[i] - yaw[i - 1]);
  }
  if (yaw.size() > 3) n.sigma_heading_rad = sigma_from_second_differences(yaw);
}

}  // namespace

GnssNoise estimate_gnss_noise(const RunLog& run) {
  GnssNoise n;
  const std::vector<GnssSample> ep = epochs(run);
  n.epochs = ep.size();
  if (ep.size() < 3) return n;
  const double span = ep.back().t_s - ep.front().t_s;
  if (span > 0.0) n.rate_hz = static_cast<double>(ep.size() - 1) / span;
  std::size_t fixed = 0;
  for (const auto& f : ep) fixed += f.fix_quality == 4 ? 1 : 0;
  n.fixed_fraction = static_cast<double>(fixed) / static_cast<double>(ep.size());
  if (run.truth.size() >= 10) {
    noise_from_truth(ep, run, n);
  } else {
    noise_from_receiver(ep, n);
  }
  return n;
}

PlantIdentification identify_plant(const RunLog& run, const IdentifyConfig& c) {
  PlantIdentification id;
  std::vector<double> ct, cv, cw, mt, mv, mw;
  for (const auto& d : run.drive) {
    ct.push_back(d.t_s), cv.push_back(d.v_mps), cw.push_back(d.omega_radps);
  }
  for (const auto& s : run.chassis) {
    mt.push_back(s.t_s), mv.push_back(s.v_mps), mw.push_back(s.omega_radps);
  }
  if (ct.empty() || mt.empty()) {
    const std::string why = ct.empty() ? "no DRIVE_CMD in the log" : "no CHASSIS_STATE in the log";
    id.speed.message = id.yaw_rate.message = why;
  } else {
    id.speed = fit_first_order_delay(ct, cv, mt, mv, c);
    id.yaw_rate = fit_first_order_delay(ct, cw, mt, mw, c);
    if (id.speed.ok) id.speed.message = "DRIVE_CMD.v_mps -> CHASSIS_STATE.v_mps";
    if (id.yaw_rate.ok) id.yaw_rate.message = "DRIVE_CMD.omega_radps -> CHASSIS_STATE.omega_radps";
    if (c.shared_delay) refit_shared_delay(ct, cv, cw, mt, mv, mw, c, id.speed, id.yaw_rate);
  }
  id.slip = fit_slip(run, c);
  id.gnss = estimate_gnss_noise(run);
  return id;
}

}  // namespace orchard::replay
