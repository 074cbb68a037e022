#include "tools/replay/report.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace orchard::replay {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string stats_row(const char* name, const eval::SegmentStats& s, const char* paper) {
  std::ostringstream o;
  o << "| " << name << " | " << fmt("%.4f", s.mean_abs_lateral_m) << " | "
    << fmt("%.4f", s.max_abs_lateral_m) << " | " << fmt("%.4f", s.rms_lateral_m) << " | "
    << fmt("%.2f", s.mean_abs_heading_rad * 180.0 / M_PI) << " | " << fmt("%.1f", s.time_s)
    << " | " << s.samples << " | " << paper << " |\n";
  return o.str();
}

std::string gains_cells(const GainSet& g) {
  return fmt("%.3f", g.lookahead_base_m) + " | " + fmt("%.3f", g.lookahead_gain_s) + " | " +
         fmt("%.3f", g.integral_gain) + " | " + fmt("%.3f", g.lateral_accel_max_mps2) + " | " +
         fmt("%.3f", g.lookahead_curvature_ratio);
}

}  // namespace


std::string score_markdown(const RunScore& sc, const std::string& title) {
  std::ostringstream o;
  const eval::TrackingStats& s = sc.stats;
  o << "## " << title << "\n\n";
  if (!s.ok) {
    o << "Not scored: " << s.message << "\n\n";
  } else {
    o << "Lateral deviation of " << to_string(sc.source) << " from the path [m]; paper = Lv et "
      << "al. Table 2, improved A* + Bezier (field).\n\n"
      << "| segment | mean | max | rms | mean heading err [deg] | time [s] | samples | paper "
         "mean / max |\n|---|---|---|---|---|---|---|---|\n"
      << stats_row("straight row", s.row, "0.0157 / 0.0457")
      << stats_row("U-turn", s.turn, "0.1081 / 0.1768")
      << stats_row("transit", s.transit, "-") << stats_row("overall", s.overall, "0.0176 / 0.1768")
      << "\nProgress " << fmt("%.2f", s.progress_m) << " of " << fmt("%.2f", s.path_length_m)
      << " m, final distance to the end " << fmt("%.3f", s.end_distance_m) << " m.\n\n";
  }
  const LoopTiming& t = sc.timing;
  const firmware::LoopStatsSummary& l = t.loop;
  o << "### Controller loop timing\n\n";
  if (!t.ok) o << "No CONTROLLER_STATUS in the log.\n\n";
  o << "| quantity | value |\n|---|---|\n"
    << "| rate [Hz] | " << fmt("%.1f", l.rate_hz) << " |\n"
    << "| cycles / overruns | " << l.cycles << " / " << l.overruns << " |\n"
    << "| wake-up jitter p50 / p99 / max [us] | " << fmt("%.1f", l.jitter_p50_us) << " / "
    << fmt("%.1f", l.jitter_p99_us) << " / " << fmt("%.1f", l.jitter_max_us) << " |\n"
    << "| compute p50 / p99 / max [us] | " << fmt("%.1f", l.compute_p50_us) << " / "
    << fmt("%.1f", l.compute_p99_us) << " / " << fmt("%.1f", l.compute_max_us) << " |\n"
    << "| DRIVE_CMD period at the logger p50 / p99 / max [ms] | "
    << fmt("%.2f", t.command_period_p50_ms) << " / " << fmt("%.2f", t.command_period_p99_ms)
    << " / " << fmt("%.2f", t.command_period_max_ms) << " |\n"
    << "| DRIVE_CMD messages / cycles missing | " << t.commands << " / " << t.cycle_gaps << " |\n"
    << "| final state | " << (t.final_state.empty() ? "-" : t.final_state) << " |\n\n";
  return o.str();
}

std::string identification_markdown(const PlantIdentification& id) {
  std::ostringstream o;
  o << "## Plant identification\n\n| fit | delay [s] | lag [s] | ramp limit [/s] | gain | RMSE "
       "| R^2 | samples | source |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, f] : {std::pair<const char*, const LagFit&>{"speed", id.speed},
                                {"yaw rate", id.yaw_rate}}) {
    if (!f.ok) {
      o << "| " << name << " | - | - | - | - | - | - | - | not identified: " << f.message << " |\n";
      continue;
    }
    o << "| " << name << " | " << fmt("%.4f", f.delay_s) << " | " << fmt("%.4f", f.lag_s) << " | "
      << (f.rate_limit > 0.95 * IdentifyConfig{}.max_rate_limit ? std::string("none")
                                                                : fmt("%.3f", f.rate_limit))
      << " | " << fmt("%.4f", f.gain) << " | " << fmt("%.4f", f.rmse) << " | "
      << fmt("%.4f", f.r2) << " | " << f.samples << " | " << f.message << " |\n";
  }
  const SlipFit& s = id.slip;
  o << "\n### Track slip\n\n";
  if (!s.ok) {
    o << "Not identified: " << s.message << "\n\n";
  } else {
    o << "Ground motion from " << s.ground_source << ", aligned by "
      << fmt("%.3f", s.time_offset_s) << " s, " << s.samples << " moving samples.\n\n"
      << "| parameter | value |\n|---|---|\n"
      << "| longitudinal slip | " << fmt("%.4f", s.longitudinal_slip) << " |\n"
      << "| ICR expansion at zero turn rate | " << fmt("%.4f", s.icr_expansion_base) << " |\n"
      << "| ICR expansion per rad/s | " << fmt("%.4f", s.icr_expansion_per_radps) << " |\n"
      << "| sideslip gain [s] | " << fmt("%.4f", s.sideslip_gain_s) << " |\n"
      << "| speed fit RMSE [m/s] / R^2 | " << fmt("%.4f", s.rmse_v_mps) << " / "
      << fmt("%.4f", s.r2_v) << " |\n"
      << "| yaw-rate fit RMSE [rad/s] / R^2 | " << fmt("%.4f", s.rmse_omega_radps) << " / "
      << fmt("%.4f", s.r2_omega) << " |\n\n";
  }
  const GnssNoise& g = id.gnss;
  o << "### GNSS noise (" << (g.from_truth ? "against SIM_TRUTH" : "from GST and heading jitter")
    << ")\n\n| epochs | rate [Hz] | position sigma [m] | heading sigma [deg] | RTK fixed |\n"
       "|---|---|---|---|---|\n| "
    << g.epochs << " | " << fmt("%.2f", g.rate_hz) << " | " << fmt("%.4f", g.sigma_position_m)
    << " | " << fmt("%.3f", g.sigma_heading_rad * 180.0 / M_PI) << " | "
    << fmt("%.1f %%", 100.0 * g.fixed_fraction) << " |\n\n";
  return o.str();
}

std::string plant_yaml(const PlantIdentification& id, const sim::VehiclePlantConfig& p) {
  std::ostringstream o;
  o << "# Identified by orchard-replay identify (speed R^2 " << fmt("%.3f", id.speed.r2)
    << ", yaw rate R^2 " << fmt("%.3f", id.yaw_rate.r2) << ")\nplant:\n"
    << "  delay_s: " << fmt("%.4f", p.delay_s) << "\n"
    << "  speed_lag_s: " << fmt("%.4f", p.speed_lag_s) << "\n"
    << "  yaw_rate_lag_s: " << fmt("%.4f", p.yaw_rate_lag_s) << "\n"
    << "  max_accel_mps2: " << fmt("%.3f", p.max_accel_mps2) << "\n"
    << "  max_yaw_accel_radps2: " << fmt("%.3f", p.max_yaw_accel_radps2) << "\n"
    << "  surface:\n"
    << "    longitudinal_slip: " << fmt("%.4f", p.surface.longitudinal_slip) << "\n"
    << "    icr_expansion_base: " << fmt("%.4f", p.surface.icr_expansion_base) << "\n"
    << "    icr_expansion_per_radps: " << fmt("%.4f", p.surface.icr_expansion_per_radps) << "\n"
    << "    sideslip_gain_s: " << fmt("%.4f", p.surface.sideslip_gain_s) << "\n";
  return o.str();
}

std::string sweep_csv(const SweepResult& sw) {
  std::ostringstream o;
  o << "rank,lookahead_base_m,lookahead_gain_s,integral_gain,lateral_accel_max_mps2,"
       "lookahead_curvature_ratio,objective,finished,time_s,row_mean_m,row_max_m,turn_mean_m,"
       "turn_max_m,overall_mean_m,"
       "overall_max_m,refined\n";
  auto line = [&o](const std::string& rank, const Candidate& c) {
    const auto& s = c.result.stats;
    const GainSet& g = c.gains;
    o << rank << ',' << g.lookahead_base_m << ',' << g.lookahead_gain_s << ',' << g.integral_gain
      << ',' << g.lateral_accel_max_mps2 << ',' << g.lookahead_curvature_ratio << ','
      << c.result.objective << ','
      << (c.result.finished ? 1 : 0) << ',' << c.result.time_s << ',' << s.row.mean_abs_lateral_m
      << ',' << s.row.max_abs_lateral_m << ',' << s.turn.mean_abs_lateral_m << ','
      << s.turn.max_abs_lateral_m << ',' << s.overall.mean_abs_lateral_m << ','
      << s.overall.max_abs_lateral_m << ',' << (c.from_refinement ? 1 : 0) << '\n';
  };
  line("baseline", sw.baseline);
  for (std::size_t i = 0; i < sw.ranked.size(); ++i) line(std::to_string(i + 1), sw.ranked[i]);
  return o.str();
}

std::string sweep_markdown(const SweepResult& sw, const ObjectiveWeights& w, std::size_t top) {
  std::ostringstream o;
  o << "## Gain sweep (re-simulation)\n\nObjective J = " << w.row_mean << " mean|e|row + "
    << w.row_max << " max|e|row + " << w.turn_mean << " mean|e|turn + " << w.turn_max
    << " max|e|turn + " << w.time_per_s << " T + " << w.unfinished_m
    << " m x (1 - progress) if unfinished; lateral deviation of the simulated true robot [m]. "
    << sw.ranked.size() << " candidates.\n\n"
    << "| rank | Ld0 [m] | Kv [s] | Ki | a_lat max [m/s^2] | Ld curvature ratio | J | row mean / "
       "max [m] | U-turn mean / max [m] | time [s] | end |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto row = [&o](const std::string& rank, const Candidate& c) {
    const auto& s = c.result.stats;
    o << "| " << rank << " | " << gains_cells(c.gains) << " | " << fmt("%.4f", c.result.objective)
      << " | " << fmt("%.4f", s.row.mean_abs_lateral_m) << " / "
      << fmt("%.4f", s.row.max_abs_lateral_m) << " | " << fmt("%.4f", s.turn.mean_abs_lateral_m)
      << " / " << fmt("%.4f", s.turn.max_abs_lateral_m) << " | " << fmt("%.1f", c.result.time_s)
      << " | " << c.result.end_state << (c.from_refinement ? " (NM)" : "") << " |\n";
  };
  row("baseline", sw.baseline);
  for (std::size_t i = 0; i < sw.ranked.size() && i < top; ++i) {
    row(std::to_string(i + 1), sw.ranked[i]);
  }
  o << "\n";
  return o.str();
}

std::string gains_yaml(const Candidate& best, const Candidate& base) {
  std::ostringstream o;
  o << "# Best gains from orchard-replay tune: objective " << fmt("%.4f", best.result.objective)
    << " (recorded gains " << fmt("%.4f", base.result.objective) << ") in re-simulation.\n"
    << "# Paste into controller.yaml.\n"
    << "pure_pursuit:\n"
    << "  lookahead_base_m: " << fmt("%.3f", best.gains.lookahead_base_m) << "\n"
    << "  lookahead_gain_s: " << fmt("%.3f", best.gains.lookahead_gain_s) << "\n"
    << "  integral_gain: " << fmt("%.3f", best.gains.integral_gain) << "\n"
    << "  lookahead_curvature_ratio: " << fmt("%.3f", best.gains.lookahead_curvature_ratio)
    << "\n"
    << "speed:\n"
    << "  lateral_accel_max_mps2: " << fmt("%.3f", best.gains.lateral_accel_max_mps2) << "\n";
  const GainSet& g = best.gains;
  if (g.law) o << "control_law: " << firmware::to_string(*g.law) << "\n";
  if (g.lqr_weight_lateral || g.lqr_weight_heading || g.lqr_weight_omega ||
      g.lqr_weight_integral) {
    o << "lqr:\n";
    if (g.lqr_weight_lateral) o << "  weight_lateral: " << fmt("%g", *g.lqr_weight_lateral) << "\n";
    if (g.lqr_weight_heading) o << "  weight_heading: " << fmt("%g", *g.lqr_weight_heading) << "\n";
    if (g.lqr_weight_omega) o << "  weight_omega: " << fmt("%g", *g.lqr_weight_omega) << "\n";
    if (g.lqr_weight_integral) {
      o << "  weight_integral: " << fmt("%g", *g.lqr_weight_integral) << "\n";
    }
  }
  if (g.estimator_yaw_noise_rad2pm || g.estimator_lateral_noise_m2pm) {
    o << "estimator:\n";
    if (g.estimator_yaw_noise_rad2pm) {
      o << "  yaw_noise_rad2pm: " << fmt("%g", *g.estimator_yaw_noise_rad2pm) << "\n";
    }
    if (g.estimator_lateral_noise_m2pm) {
      o << "  lateral_noise_m2pm: " << fmt("%g", *g.estimator_lateral_noise_m2pm) << "\n";
    }
  }
  return o.str();
}

}  // namespace orchard::replay
